<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Place global declarations here.</declaration>
	<template>
		<name x="5" y="5">Template</name>
		<declaration>// Place local declarations here.</declaration>
		<location id="id0" x="204" y="204">
			<name x="194" y="170">l3</name>
		</location>
		<location id="id1" x="0" y="204">
			<name x="-10" y="170">l2</name>
		</location>
		<location id="id2" x="204" y="0">
			<name x="194" y="-34">l1</name>
		</location>
		<location id="id3" x="0" y="0">
			<name x="-10" y="-34">l0</name>
		</location>
		<init ref="id3"/>
		<transition>
			<source ref="id2"/>
			<target ref="id0"/>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id1"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
		</transition>
	</template>
	<system>// Place template instantiations here.
Process = Template();
// List one or more processes to be composed into a system.
system Process;
    </system>
	<queries>
		<query>
			<formula></formula>
			<comment>l0 2 l1</comment>
		</query>
		<query>
			<formula></formula>
			<comment>0</comment>
		</query>
	</queries>
</nta>
