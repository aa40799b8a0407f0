<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Fischer's protocol with three processes, as in clocksmith::models::fischer(3, 2, false).
const int N = 3;
const int K = 2;
typedef int[1,N] pid_t;
int[0,N] id = 0;</declaration>
	<template>
		<name>P</name>
		<parameter>const pid_t pid</parameter>
		<declaration>clock x;</declaration>
		<location id="id0">
			<name>A</name>
		</location>
		<location id="id1">
			<name>req</name>
			<label kind="invariant">x &lt;= K</label>
		</location>
		<location id="id2">
			<name>wait</name>
		</location>
		<location id="id3">
			<name>cs</name>
		</location>
		<init ref="id0"/>
		<transition>
			<source ref="id0"/>
			<target ref="id1"/>
			<label kind="guard">id == 0</label>
			<label kind="assignment">x = 0</label>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id2"/>
			<label kind="guard">x &lt;= K</label>
			<label kind="assignment">x = 0, id = pid</label>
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
			<label kind="guard">x &gt; K &amp;&amp; id == pid</label>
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
			<formula>A[] not ((P(1).cs and P(2).cs) or (P(1).cs and P(3).cs) or (P(2).cs and P(3).cs))</formula>
			<comment>mutual exclusion</comment>
		</query>
		<query>
			<formula>E&lt;&gt; P(1).cs</formula>
			<comment>the first process can enter</comment>
		</query>
	</queries>
</nta>
