<?xml version="1.0" encoding="utf-8"?>
<!-- A lamp with the queries of a statistical UPPAAL file: a section
     heading, statistical queries and CTL queries side by side. -->
<nta>
<declaration>clock x;</declaration>
<template>
<name>Lamp</name>
<location id="off"><name>Off</name><label kind="invariant">x &lt;= 3</label></location>
<location id="on"><name>On</name></location>
<init ref="off"/>
<transition><source ref="off"/><target ref="on"/><label kind="guard">x &gt;= 2</label></transition>
</template>
<system>system Lamp;</system>
<queries>
<query><formula>// Reachability</formula><comment></comment></query>
<query><formula>E&lt;&gt; Lamp.On</formula><comment>The lamp can be turned on.</comment></query>
<query><formula>Pr[&lt;=10](&lt;&gt; Lamp.On)</formula><comment>How likely, within 10.</comment></query>
<query><formula>simulate[&lt;=10]{x}</formula><comment></comment></query>
<query><formula>A[] not Lamp.On</formula><comment>Fails.</comment></query>
</queries>
</nta>
