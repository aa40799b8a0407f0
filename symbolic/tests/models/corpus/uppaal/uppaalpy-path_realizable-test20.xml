<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Place global declarations here.
clock x;</declaration>
	<template>
		<name x="5" y="5">Template</name>
		<declaration>// Place local declarations here.
</declaration>
		<location id="id0" x="612" y="0">
			<name x="602" y="-34">l3</name>
			<label kind="invariant" x="595" y="17">x &gt;= 20</label>
		</location>
		<location id="id1" x="408" y="0">
			<name x="398" y="-34">l2</name>
			<label kind="invariant" x="391" y="17">x &gt;= 10</label>
		</location>
		<location id="id2" x="204" y="0">
			<name x="194" y="-34">l1</name>
		</location>
		<location id="id3" x="0" y="0">
			<name x="-10" y="-34">l0</name>
			<label kind="invariant" x="-10" y="17">x &lt;= 20</label>
		</location>
		<init ref="id3"/>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
			<label kind="guard" x="476" y="-25">x == 20</label>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id1"/>
			<label kind="guard" x="263" y="-25">x == 10</label>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
			<label kind="guard" x="76" y="-34">x == 10</label>
			<label kind="assignment" x="85" y="-17">x = 0</label>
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
			<comment>l0 2 l1 1 l2 0 l3</comment>
		</query>
		<query>
			<formula></formula>
			<comment>0</comment>
		</query>
	</queries>
</nta>
