<?xml version="1.0" encoding="utf-8"?>
<!-- A counter with UPPAAL's value queries: n is 2 or 5 in A, 5 or 8 in B;
     x is at most 3 in A and grows without bound in B. -->
<nta>
<declaration>clock x; int[0,9] n = 2; typedef int[0,1] id_t;</declaration>
<template>
<name>P</name>
<location id="a"><name>A</name><label kind="invariant">x &lt;= 3</label></location>
<location id="b"><name>B</name></location>
<init ref="a"/>
<transition><source ref="a"/><target ref="b"/><label kind="guard">x &gt;= 2</label><label kind="assignment">n = n + 3</label></transition>
<transition><source ref="b"/><target ref="a"/><label kind="guard">n &lt; 7</label><label kind="assignment">x = 0</label></transition>
</template>
<system>system P;</system>
<queries>
<query><formula>sup: n</formula><comment>The largest count.</comment></query>
<query><formula>sup{P.A}: n, x</formula><comment></comment></query>
<query><formula>inf{P.B and forall (i : id_t) n != i}: x</formula><comment></comment></query>
<query><formula>sup: x</formula><comment>Unbounded: at least the cap.</comment></query>
<query><formula>sup{n &gt; 8}: n</formula><comment>No such state.</comment></query>
<query><formula>E&lt;&gt; P.B</formula><comment></comment></query>
</queries>
</nta>
