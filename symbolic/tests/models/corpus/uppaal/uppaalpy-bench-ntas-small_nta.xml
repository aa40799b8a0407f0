<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Place global declarations here.</declaration>
	<template>
		<name x="5" y="5">Test1</name>
		<declaration>// Place local declarations here.
clock x, y;</declaration>
		<location id="id0" x="204" y="204">
			<name x="194" y="170">l2</name>
			<label kind="invariant" x="194" y="221">x &lt;= 100 &amp;&amp; x &gt;= 0</label>
		</location>
		<location id="id1" x="204" y="0">
			<name x="194" y="-34">l1</name>
			<label kind="invariant" x="187" y="-51">y &gt; 7</label>
		</location>
		<location id="id2" x="0" y="0">
			<name x="-10" y="-34">l0</name>
			<label kind="invariant" x="-10" y="17">x &lt;= 10</label>
		</location>
		<init ref="id2"/>
		<transition>
			<source ref="id2"/>
			<target ref="id0"/>
			<label kind="guard" x="68" y="102">x &gt; 100</label>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
			<label kind="guard" x="246" y="34">y &gt;= 100</label>
			<nail x="272" y="102"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id1"/>
			<label kind="guard" x="76" y="-25">x &gt;= 5</label>
			<label kind="assignment" x="85" y="0">x = 0</label>
		</transition>
	</template>
	<template>
		<name>Test2</name>
		<declaration>clock x;</declaration>
		<location id="id3" x="238" y="0">
			<name x="228" y="-34">l1</name>
			<label kind="invariant" x="228" y="17">x &lt;= 50</label>
		</location>
		<location id="id4" x="0" y="0">
			<name x="-10" y="-34">l0</name>
			<label kind="invariant" x="-10" y="17">x &gt;= 0</label>
		</location>
		<init ref="id4"/>
		<transition>
			<source ref="id4"/>
			<target ref="id3"/>
			<label kind="guard" x="59" y="-25">x &lt;= 10 &amp;&amp; x &gt;= 5</label>
		</transition>
	</template>
	<system>// Place template instantiations here.
Process1 = Test1();
Process2 = Test2();
// List one or more processes to be composed into a system.
system Process1, Process2;
  </system>
	<queries>
		<query>
			<formula></formula>
			<comment></comment>
		</query>
	</queries>
</nta>
