<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Place global declarations here.</declaration>
	<template>
		<name x="5" y="5">Template</name>
		<declaration>// Place local declarations here.
clock x;</declaration>
		<location id="id0" x="0" y="0">
			<name x="-10" y="-34">l0</name>
			<label kind="invariant" x="-10" y="17">x &lt;= 10</label>
		</location>
		<location id="id1" x="204" y="0">
			<name x="194" y="-34">l1</name>
			<label kind="invariant" x="194" y="17">x &lt;= 20</label>
		</location>
		<location id="id2" x="102" y="170">
			<name x="92" y="136">l2</name>
			<label kind="invariant" x="92" y="187">x &gt;= 25</label>
		</location>
		<init ref="id0"/>
		<transition>
			<source ref="id2"/>
			<target ref="id0"/>
			<label kind="guard" x="17" y="76">x == 10</label>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id2"/>
		</transition>
		<transition>
			<source ref="id0"/>
			<target ref="id1"/>
			<label kind="guard" x="76" y="-25">x &gt;= 15</label>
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
			<comment>l0 2 l1 1 l2 0 l0</comment>
		</query>
		<query>
			<formula></formula>
			<comment>0</comment>
		</query>
	</queries>
</nta>
