<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Fischer's mutual exclusion protocol, three processes.
const int N = 3;
typedef int[1,N] id_t;
int[0,N] id;
const int k = 2;</declaration>
	<template>
		<name x="5" y="5">P</name>
		<parameter>const id_t pid</parameter>
		<declaration>clock x;</declaration>
		<location id="id0" x="0" y="0">
			<name x="-10" y="-34">A</name>
		</location>
		<location id="id1" x="150" y="0">
			<name x="140" y="-34">req</name>
			<label kind="invariant" x="140" y="17">x &lt;= k</label>
		</location>
		<location id="id2" x="150" y="150">
			<name x="140" y="116">wait</name>
		</location>
		<location id="id3" x="0" y="150">
			<name x="-10" y="116">cs</name>
		</location>
		<init ref="id0"/>
		<transition>
			<source ref="id0"/>
			<target ref="id1"/>
			<label kind="guard" x="20" y="-30">id == 0</label>
			<label kind="assignment" x="20" y="-15">x = 0</label>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id2"/>
			<label kind="guard">x &lt;= k</label>
			<label kind="assignment">x = 0,
id = pid</label>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id1"/>
			<label kind="guard">id == 0</label>
			<label kind="assignment">x = 0</label>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id3"/>
			<label kind="guard">x &gt; k &amp;&amp; id == pid</label>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id0"/>
			<label kind="assignment">id = 0</label>
		</transition>
	</template>
	<system>system P;</system>
	<queries>
		<query>
			<formula>A[] not (P(1).cs and P(2).cs)</formula>
			<comment>Mutual exclusion.</comment>
		</query>
		<query>
			<formula>E&lt;&gt; P(1).cs</formula>
			<comment>Process 1 can enter.</comment>
		</query>
		<query>
			<formula>A[] not deadlock</formula>
			<comment></comment>
		</query>
		<query>
			<formula>P(1).req --&gt; P(1).cs</formula>
			<comment>Not guaranteed: another process may always win.</comment>
		</query>
	</queries>
</nta>
