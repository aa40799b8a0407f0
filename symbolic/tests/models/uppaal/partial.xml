<?xml version="1.0" encoding="utf-8"?>
<nta>
	<declaration>typedef int[0,1] bit_t;
int[0,4] hits;</declaration>
	<template>
		<name>Two</name>
		<parameter>const bit_t a, int[0,2] b</parameter>
		<declaration>typedef int[0,2] small_t;
const int STEP = a + b;</declaration>
		<location id="l0"><name>Off</name></location>
		<location id="l1"><name>On</name></location>
		<init ref="l0"/>
		<transition>
			<source ref="l0"/><target ref="l1"/>
			<label kind="select">s : small_t, t : int[0, STEP]</label>
			<label kind="guard">s == b &amp;&amp; t == STEP &amp;&amp; hits + t &lt;= 4</label>
			<label kind="assignment">hits += STEP</label>
		</transition>
	</template>
	<system>Q(bit_t j) = Two(j, 1);
Single = Two(1, 2);
system Q, Single;</system>
	<queries>
		<query><formula>E&lt;&gt; Q(0).On and Q(1).On</formula><comment/></query>
		<query><formula>E&lt;&gt; Q(1).On and Single.On</formula><comment>2 + 3 &gt; 4</comment></query>
		<query><formula>A[] hits &lt;= 4</formula><comment/></query>
	</queries>
</nta>
