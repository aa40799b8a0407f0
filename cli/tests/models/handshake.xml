<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// A sender and a receiver shaking hands over two channels, for the pictures' tests:
// a select, guards, syncs, updates, an invariant, an urgent and a committed location, a self-loop.
chan req, ack;
int[0,3] sent = 0;
int[0,9] got = 0;
bool busy = false;</declaration>
	<template>
		<name>Sender</name>
		<declaration>clock x;</declaration>
		<location id="s0">
			<name>Idle</name>
			<label kind="invariant">x &lt;= 4</label>
		</location>
		<location id="s1">
			<name>Waiting</name>
		</location>
		<location id="s2">
			<name>Done</name>
			<urgent/>
		</location>
		<init ref="s0"/>
		<transition>
			<source ref="s0"/>
			<target ref="s1"/>
			<label kind="select">v : int[1,3]</label>
			<label kind="guard">x &gt;= 1 &amp;&amp; sent &lt; 3</label>
			<label kind="synchronisation">req!</label>
			<label kind="assignment">sent = sent + 1, got = v</label>
		</transition>
		<transition>
			<source ref="s1"/>
			<target ref="s0"/>
			<label kind="synchronisation">ack?</label>
			<label kind="assignment">x = 0</label>
		</transition>
		<transition>
			<source ref="s0"/>
			<target ref="s2"/>
			<label kind="guard">sent == 3</label>
		</transition>
		<transition>
			<source ref="s2"/>
			<target ref="s2"/>
			<label kind="assignment">busy = false</label>
		</transition>
	</template>
	<template>
		<name>Receiver</name>
		<location id="r0">
			<name>Ready</name>
		</location>
		<location id="r1">
			<name>Got</name>
			<committed/>
		</location>
		<init ref="r0"/>
		<transition>
			<source ref="r0"/>
			<target ref="r1"/>
			<label kind="synchronisation">req?</label>
			<label kind="assignment">busy = true</label>
		</transition>
		<transition>
			<source ref="r1"/>
			<target ref="r0"/>
			<label kind="synchronisation">ack!</label>
			<label kind="assignment">busy = false</label>
		</transition>
	</template>
	<system>system Sender, Receiver;</system>
	<queries>
		<query>
			<formula>E&lt;&gt; Sender.Done and got == 3</formula>
		</query>
		<query>
			<formula>A[] sent &lt; 3</formula>
		</query>
	</queries>
</nta>
