<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Place global declarations here.</declaration>
	<template>
		<name x="5" y="5">Template</name>
		<declaration>// Place local declarations here.</declaration>
		<location id="id0" x="0" y="0">
			<name x="-10" y="-34">l0</name>
		</location>
		<location id="id1" x="102" y="0">
			<name x="92" y="-34">l1</name>
		</location>
		<location id="id2" x="204" y="0">
			<name x="194" y="-34">l2</name>
		</location>
		<location id="id3" x="306" y="0">
			<name x="296" y="-34">l3</name>
		</location>
		<init ref="id0"/>
		<transition>
			<source ref="id2"/>
			<target ref="id3"/>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id2"/>
		</transition>
		<transition>
			<source ref="id0"/>
			<target ref="id1"/>
		</transition>
	</template>
	<template>
		<name>Template2</name>
		<location id="id4" x="0" y="0">
			<name x="-10" y="-34">l0</name>
		</location>
		<location id="id5" x="102" y="0">
			<name x="92" y="-34">l1</name>
		</location>
		<location id="id6" x="204" y="0">
			<name x="194" y="-34">l2</name>
		</location>
		<location id="id7" x="102" y="102">
			<name x="92" y="68">l3</name>
		</location>
		<init ref="id4"/>
		<transition>
			<source ref="id6"/>
			<target ref="id7"/>
		</transition>
		<transition>
			<source ref="id5"/>
			<target ref="id6"/>
		</transition>
		<transition>
			<source ref="id4"/>
			<target ref="id5"/>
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
			<comment>l1 1 l2 0 l3</comment>
		</query>
		<query>
			<formula></formula>
			<comment>1</comment>
		</query>
	</queries>
</nta>
