<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Place global declarations here.
clock x;
clock y;</declaration>
	<template>
		<name x="5" y="5">Template</name>
		<declaration>// Place local declarations here.
</declaration>
		<location id="id0" x="238" y="0">
			<name x="228" y="-34">l1</name>
		</location>
		<location id="id1" x="0" y="0">
			<name x="-10" y="-34">l0</name>
			<label kind="invariant" x="-25" y="17">x &lt;= 5</label>
		</location>
		<init ref="id1"/>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
			<label kind="guard" x="93" y="-25">y &gt;= 20</label>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id1"/>
			<label kind="guard" x="-25" y="-170">x &gt;= 5</label>
			<label kind="assignment" x="-17" y="-153">x = 0</label>
			<nail x="-68" y="-68"/>
			<nail x="0" y="-136"/>
			<nail x="68" y="-68"/>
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
			<comment>l0 1 l0 1 l0 1 l0 0 l1</comment>
		</query>
		<query>
			<formula></formula>
			<comment>0</comment>
		</query>
	</queries>
</nta>
