<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Place global declarations here.
chan c1;</declaration>
	<template>
		<name x="5" y="5">Template1</name>
		<declaration>// Place local declarations here.
clock x, y, z, t, u, v, w;</declaration>
		<location id="id0" x="-306" y="-34">
			<name x="-316" y="-68">l24</name>
		</location>
		<location id="id1" x="-306" y="204">
			<name x="-316" y="170">l23</name>
		</location>
		<location id="id2" x="-306" y="442">
			<name x="-316" y="408">l22</name>
		</location>
		<location id="id3" x="0" y="442">
			<name x="-10" y="408">l14</name>
		</location>
		<location id="id4" x="382" y="442">
			<name x="372" y="408">l13</name>
			<label kind="invariant" x="372" y="459">y &lt;= 10</label>
		</location>
		<location id="id5" x="748" y="442">
			<name x="738" y="408">l12</name>
			<label kind="invariant" x="738" y="459">x &lt;= 0 &amp;&amp; x &gt;= 0</label>
		</location>
		<location id="id6" x="34" y="204">
			<name x="24" y="170">l21</name>
		</location>
		<location id="id7" x="204" y="204">
			<name x="194" y="170">l20</name>
			<label kind="invariant" x="93" y="221">x &lt;= 20 &amp;&amp; y &lt;= 20 &amp;&amp; z &lt;= 20</label>
		</location>
		<location id="id8" x="204" y="34">
			<name x="194" y="0">l19</name>
		</location>
		<location id="id9" x="374" y="34">
			<name x="364" y="0">l18</name>
		</location>
		<location id="id10" x="374" y="204">
			<name x="364" y="170">l17</name>
		</location>
		<location id="id11" x="544" y="204">
			<name x="534" y="170">l16</name>
		</location>
		<location id="id12" x="544" y="340">
			<name x="534" y="306">l15</name>
		</location>
		<location id="id13" x="748" y="204">
			<name x="738" y="170">l11</name>
			<label kind="invariant" x="738" y="221">x &lt;= 0</label>
		</location>
		<location id="id14" x="748" y="34">
			<name x="738" y="0">l10</name>
			<label kind="invariant" x="738" y="51">x &lt;= 10</label>
		</location>
		<location id="id15" x="612" y="34">
			<name x="602" y="0">l8</name>
			<label kind="invariant" x="578" y="51">x &lt;= 100</label>
		</location>
		<location id="id16" x="748" y="-204">
			<name x="738" y="-238">l9</name>
		</location>
		<location id="id17" x="612" y="-204">
			<name x="602" y="-238">l7</name>
			<label kind="invariant" x="602" y="-187">t &gt;= 4</label>
		</location>
		<location id="id18" x="612" y="-374">
			<name x="602" y="-408">l6</name>
			<label kind="invariant" x="602" y="-357">y &lt;= 100</label>
		</location>
		<location id="id19" x="238" y="-34">
			<name x="228" y="-68">l2</name>
			<label kind="invariant" x="170" y="-25">w &gt;= 5 &amp;&amp; y &lt;= 100</label>
		</location>
		<location id="id20" x="442" y="-34">
			<name x="432" y="-68">l5</name>
			<label kind="invariant" x="408" y="-17">x &gt;= 40</label>
		</location>
		<location id="id21" x="442" y="-204">
			<name x="432" y="-238">l4</name>
		</location>
		<location id="id22" x="442" y="-374">
			<name x="432" y="-408">l3</name>
			<label kind="invariant" x="374" y="-408">u &gt;= 4 &amp;&amp; u &lt;= 100</label>
		</location>
		<location id="id23" x="34" y="-34">
			<name x="24" y="-68">l0</name>
			<label kind="invariant" x="24" y="-17">x &lt;= 10</label>
		</location>
		<location id="id24" x="238" y="-204">
			<name x="228" y="-238">l1</name>
		</location>
		<init ref="id23"/>
		<transition>
			<source ref="id0"/>
			<target ref="id23"/>
			<label kind="synchronisation" x="-288" y="-51">c1!</label>
			<label kind="assignment" x="-288" y="-34">x = 0, y = 0, z = 0</label>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id6"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id1"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id12"/>
			<nail x="0" y="340"/>
		</transition>
		<transition>
			<source ref="id4"/>
			<target ref="id3"/>
			<label kind="guard" x="161" y="416">t &gt;= 10</label>
		</transition>
		<transition>
			<source ref="id5"/>
			<target ref="id4"/>
		</transition>
		<transition>
			<source ref="id13"/>
			<target ref="id5"/>
			<label kind="assignment" x="748" y="323">t = 0, u = 0, v = 0, w = 0</label>
		</transition>
		<transition>
			<source ref="id6"/>
			<target ref="id23"/>
			<label kind="synchronisation" x="34" y="68">c1!</label>
			<label kind="assignment" x="34" y="85">u = 0, v = 0, w = 0</label>
		</transition>
		<transition>
			<source ref="id23"/>
			<target ref="id22"/>
			<label kind="guard" x="52" y="-476">x - y &gt;= 10 &amp;&amp; z &lt;= 20 &amp;&amp; u == 3</label>
			<nail x="34" y="-442"/>
			<nail x="442" y="-442"/>
		</transition>
		<transition>
			<source ref="id7"/>
			<target ref="id6"/>
		</transition>
		<transition>
			<source ref="id8"/>
			<target ref="id7"/>
		</transition>
		<transition>
			<source ref="id9"/>
			<target ref="id8"/>
		</transition>
		<transition>
			<source ref="id10"/>
			<target ref="id9"/>
		</transition>
		<transition>
			<source ref="id11"/>
			<target ref="id10"/>
		</transition>
		<transition>
			<source ref="id12"/>
			<target ref="id11"/>
		</transition>
		<transition>
			<source ref="id13"/>
			<target ref="id12"/>
			<label kind="guard" x="562" y="238">x &gt;= 1</label>
		</transition>
		<transition>
			<source ref="id14"/>
			<target ref="id13"/>
			<label kind="assignment" x="748" y="119">x = 0, y = 0, z = 0</label>
		</transition>
		<transition>
			<source ref="id15"/>
			<target ref="id14"/>
			<label kind="assignment" x="630" y="34">x = 0</label>
		</transition>
		<transition>
			<source ref="id16"/>
			<target ref="id14"/>
			<label kind="guard" x="748" y="-119">t &lt;= 4</label>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id15"/>
			<nail x="510" y="34"/>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id16"/>
			<label kind="guard" x="510" y="-68">t - u &gt;= 4</label>
			<nail x="612" y="-34"/>
		</transition>
		<transition>
			<source ref="id17"/>
			<target ref="id16"/>
			<label kind="guard" x="637" y="-229">u - x &gt;= 10</label>
		</transition>
		<transition>
			<source ref="id18"/>
			<target ref="id16"/>
			<label kind="guard" x="630" y="-323">x == 10</label>
			<label kind="assignment" x="630" y="-289">t = 0</label>
		</transition>
		<transition>
			<source ref="id18"/>
			<target ref="id21"/>
			<label kind="guard" x="460" y="-323">y &gt;= 50</label>
		</transition>
		<transition>
			<source ref="id21"/>
			<target ref="id17"/>
			<label kind="synchronisation" x="510" y="-221">c1?</label>
		</transition>
		<transition>
			<source ref="id22"/>
			<target ref="id18"/>
		</transition>
		<transition>
			<source ref="id19"/>
			<target ref="id20"/>
			<label kind="guard" x="272" y="-51">t == 0 &amp;&amp; x &gt;= 5</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id19"/>
			<label kind="guard" x="212" y="-110">x - t == 3</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id22"/>
			<label kind="assignment" x="213" y="-391">x = 0, y = 0, z = 0</label>
			<nail x="238" y="-374"/>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id21"/>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id20"/>
			<label kind="guard" x="323" y="-136">t &gt;= 5</label>
		</transition>
		<transition>
			<source ref="id22"/>
			<target ref="id21"/>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id21"/>
			<label kind="guard" x="272" y="-229">x == 10 &amp;&amp; y == 10</label>
			<label kind="assignment" x="256" y="-204">w = 0</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id22"/>
			<label kind="guard" x="289" y="-340">u &gt;= 3 &amp;&amp; y &lt;= 4</label>
		</transition>
		<transition>
			<source ref="id23"/>
			<target ref="id24"/>
			<label kind="guard" x="85" y="-144">y &gt;= 20</label>
			<label kind="assignment" x="85" y="-110">z = 0,
x = 0</label>
		</transition>
	</template>
	<template>
		<name x="5" y="5">Template2</name>
		<declaration>// Place local declarations here.
clock x, y, z, t, u, v, w;</declaration>
		<location id="id0" x="-306" y="-34">
			<name x="-316" y="-68">l24</name>
		</location>
		<location id="id1" x="-306" y="204">
			<name x="-316" y="170">l23</name>
		</location>
		<location id="id2" x="-306" y="442">
			<name x="-316" y="408">l22</name>
		</location>
		<location id="id3" x="0" y="442">
			<name x="-10" y="408">l14</name>
		</location>
		<location id="id4" x="382" y="442">
			<name x="372" y="408">l13</name>
			<label kind="invariant" x="372" y="459">y &lt;= 10</label>
		</location>
		<location id="id5" x="748" y="442">
			<name x="738" y="408">l12</name>
			<label kind="invariant" x="738" y="459">x &lt;= 0 &amp;&amp; x &gt;= 0</label>
		</location>
		<location id="id6" x="34" y="204">
			<name x="24" y="170">l21</name>
		</location>
		<location id="id7" x="204" y="204">
			<name x="194" y="170">l20</name>
			<label kind="invariant" x="93" y="221">x &lt;= 20 &amp;&amp; y &lt;= 20 &amp;&amp; z &lt;= 20</label>
		</location>
		<location id="id8" x="204" y="34">
			<name x="194" y="0">l19</name>
		</location>
		<location id="id9" x="374" y="34">
			<name x="364" y="0">l18</name>
		</location>
		<location id="id10" x="374" y="204">
			<name x="364" y="170">l17</name>
		</location>
		<location id="id11" x="544" y="204">
			<name x="534" y="170">l16</name>
		</location>
		<location id="id12" x="544" y="340">
			<name x="534" y="306">l15</name>
		</location>
		<location id="id13" x="748" y="204">
			<name x="738" y="170">l11</name>
			<label kind="invariant" x="738" y="221">x &lt;= 0</label>
		</location>
		<location id="id14" x="748" y="34">
			<name x="738" y="0">l10</name>
			<label kind="invariant" x="738" y="51">x &lt;= 10</label>
		</location>
		<location id="id15" x="612" y="34">
			<name x="602" y="0">l8</name>
			<label kind="invariant" x="578" y="51">x &lt;= 100</label>
		</location>
		<location id="id16" x="748" y="-204">
			<name x="738" y="-238">l9</name>
		</location>
		<location id="id17" x="612" y="-204">
			<name x="602" y="-238">l7</name>
			<label kind="invariant" x="602" y="-187">t &gt;= 4</label>
		</location>
		<location id="id18" x="612" y="-374">
			<name x="602" y="-408">l6</name>
			<label kind="invariant" x="602" y="-357">y &lt;= 100</label>
		</location>
		<location id="id19" x="238" y="-34">
			<name x="228" y="-68">l2</name>
			<label kind="invariant" x="170" y="-25">w &gt;= 5 &amp;&amp; y &lt;= 100</label>
		</location>
		<location id="id20" x="442" y="-34">
			<name x="432" y="-68">l5</name>
			<label kind="invariant" x="408" y="-17">x &gt;= 40</label>
		</location>
		<location id="id21" x="442" y="-204">
			<name x="432" y="-238">l4</name>
		</location>
		<location id="id22" x="442" y="-374">
			<name x="432" y="-408">l3</name>
			<label kind="invariant" x="374" y="-408">u &gt;= 4 &amp;&amp; u &lt;= 100</label>
		</location>
		<location id="id23" x="34" y="-34">
			<name x="24" y="-68">l0</name>
			<label kind="invariant" x="24" y="-17">x &lt;= 10</label>
		</location>
		<location id="id24" x="238" y="-204">
			<name x="228" y="-238">l1</name>
		</location>
		<init ref="id23"/>
		<transition>
			<source ref="id0"/>
			<target ref="id23"/>
			<label kind="synchronisation" x="-288" y="-51">c1?</label>
			<label kind="assignment" x="-288" y="-34">x = 0, y = 0, z = 0</label>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id6"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id1"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id12"/>
			<nail x="0" y="340"/>
		</transition>
		<transition>
			<source ref="id4"/>
			<target ref="id3"/>
			<label kind="guard" x="161" y="416">t &gt;= 10</label>
		</transition>
		<transition>
			<source ref="id5"/>
			<target ref="id4"/>
		</transition>
		<transition>
			<source ref="id13"/>
			<target ref="id5"/>
			<label kind="assignment" x="748" y="323">t = 0, u = 0, v = 0, w = 0</label>
		</transition>
		<transition>
			<source ref="id6"/>
			<target ref="id23"/>
			<label kind="synchronisation" x="34" y="68">c1?</label>
			<label kind="assignment" x="34" y="85">u = 0, v = 0, w = 0</label>
		</transition>
		<transition>
			<source ref="id23"/>
			<target ref="id22"/>
			<label kind="guard" x="52" y="-476">x - y &gt;= 10 &amp;&amp; z &lt;= 20 &amp;&amp; u == 3</label>
			<nail x="34" y="-442"/>
			<nail x="442" y="-442"/>
		</transition>
		<transition>
			<source ref="id7"/>
			<target ref="id6"/>
		</transition>
		<transition>
			<source ref="id8"/>
			<target ref="id7"/>
		</transition>
		<transition>
			<source ref="id9"/>
			<target ref="id8"/>
		</transition>
		<transition>
			<source ref="id10"/>
			<target ref="id9"/>
		</transition>
		<transition>
			<source ref="id11"/>
			<target ref="id10"/>
		</transition>
		<transition>
			<source ref="id12"/>
			<target ref="id11"/>
		</transition>
		<transition>
			<source ref="id13"/>
			<target ref="id12"/>
			<label kind="guard" x="562" y="238">x &gt;= 1</label>
		</transition>
		<transition>
			<source ref="id14"/>
			<target ref="id13"/>
			<label kind="assignment" x="748" y="119">x = 0, y = 0, z = 0</label>
		</transition>
		<transition>
			<source ref="id15"/>
			<target ref="id14"/>
			<label kind="assignment" x="630" y="34">x = 0</label>
		</transition>
		<transition>
			<source ref="id16"/>
			<target ref="id14"/>
			<label kind="guard" x="748" y="-119">t &lt;= 4</label>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id15"/>
			<nail x="510" y="34"/>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id16"/>
			<label kind="guard" x="510" y="-68">t - u &gt;= 4</label>
			<nail x="612" y="-34"/>
		</transition>
		<transition>
			<source ref="id17"/>
			<target ref="id16"/>
			<label kind="guard" x="637" y="-229">u - x &gt;= 10</label>
		</transition>
		<transition>
			<source ref="id18"/>
			<target ref="id16"/>
			<label kind="guard" x="630" y="-323">x == 10</label>
			<label kind="assignment" x="630" y="-289">t = 0</label>
		</transition>
		<transition>
			<source ref="id18"/>
			<target ref="id21"/>
			<label kind="guard" x="460" y="-323">y &gt;= 50</label>
		</transition>
		<transition>
			<source ref="id21"/>
			<target ref="id17"/>
			<label kind="synchronisation" x="510" y="-221">c1?</label>
		</transition>
		<transition>
			<source ref="id22"/>
			<target ref="id18"/>
		</transition>
		<transition>
			<source ref="id19"/>
			<target ref="id20"/>
			<label kind="guard" x="272" y="-51">t == 0 &amp;&amp; x &gt;= 5</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id19"/>
			<label kind="guard" x="212" y="-110">x - t == 3</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id22"/>
			<label kind="assignment" x="213" y="-391">x = 0, y = 0, z = 0</label>
			<nail x="238" y="-374"/>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id21"/>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id20"/>
			<label kind="guard" x="323" y="-136">t &gt;= 5</label>
		</transition>
		<transition>
			<source ref="id22"/>
			<target ref="id21"/>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id21"/>
			<label kind="guard" x="272" y="-229">x == 10 &amp;&amp; y == 10</label>
			<label kind="assignment" x="256" y="-204">w = 0</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id22"/>
			<label kind="guard" x="289" y="-340">u &gt;= 3 &amp;&amp; y &lt;= 4</label>
		</transition>
		<transition>
			<source ref="id23"/>
			<target ref="id24"/>
			<label kind="guard" x="85" y="-144">y &gt;= 20</label>
			<label kind="assignment" x="85" y="-110">z = 0,
x = 0</label>
		</transition>
	</template>
	<template>
		<name x="5" y="5">Template3</name>
		<declaration>// Place local declarations here.
clock x, y, z, t, u, v, w;</declaration>
		<location id="id0" x="-306" y="-34">
			<name x="-316" y="-68">l24</name>
		</location>
		<location id="id1" x="-306" y="204">
			<name x="-316" y="170">l23</name>
		</location>
		<location id="id2" x="-306" y="442">
			<name x="-316" y="408">l22</name>
		</location>
		<location id="id3" x="0" y="442">
			<name x="-10" y="408">l14</name>
		</location>
		<location id="id4" x="382" y="442">
			<name x="372" y="408">l13</name>
			<label kind="invariant" x="372" y="459">y &lt;= 10</label>
		</location>
		<location id="id5" x="748" y="442">
			<name x="738" y="408">l12</name>
			<label kind="invariant" x="738" y="459">x &lt;= 0 &amp;&amp; x &gt;= 0</label>
		</location>
		<location id="id6" x="34" y="204">
			<name x="24" y="170">l21</name>
		</location>
		<location id="id7" x="204" y="204">
			<name x="194" y="170">l20</name>
			<label kind="invariant" x="93" y="221">x &lt;= 20 &amp;&amp; y &lt;= 20 &amp;&amp; z &lt;= 20</label>
		</location>
		<location id="id8" x="204" y="34">
			<name x="194" y="0">l19</name>
		</location>
		<location id="id9" x="374" y="34">
			<name x="364" y="0">l18</name>
		</location>
		<location id="id10" x="374" y="204">
			<name x="364" y="170">l17</name>
		</location>
		<location id="id11" x="544" y="204">
			<name x="534" y="170">l16</name>
		</location>
		<location id="id12" x="544" y="340">
			<name x="534" y="306">l15</name>
		</location>
		<location id="id13" x="748" y="204">
			<name x="738" y="170">l11</name>
			<label kind="invariant" x="738" y="221">x &lt;= 0</label>
		</location>
		<location id="id14" x="748" y="34">
			<name x="738" y="0">l10</name>
			<label kind="invariant" x="738" y="51">x &lt;= 10</label>
		</location>
		<location id="id15" x="612" y="34">
			<name x="602" y="0">l8</name>
			<label kind="invariant" x="578" y="51">x &lt;= 100</label>
		</location>
		<location id="id16" x="748" y="-204">
			<name x="738" y="-238">l9</name>
		</location>
		<location id="id17" x="612" y="-204">
			<name x="602" y="-238">l7</name>
			<label kind="invariant" x="602" y="-187">t &gt;= 4</label>
		</location>
		<location id="id18" x="612" y="-374">
			<name x="602" y="-408">l6</name>
			<label kind="invariant" x="602" y="-357">y &lt;= 100</label>
		</location>
		<location id="id19" x="238" y="-34">
			<name x="228" y="-68">l2</name>
			<label kind="invariant" x="170" y="-25">w &gt;= 5 &amp;&amp; y &lt;= 100</label>
		</location>
		<location id="id20" x="442" y="-34">
			<name x="432" y="-68">l5</name>
			<label kind="invariant" x="408" y="-17">x &gt;= 40</label>
		</location>
		<location id="id21" x="442" y="-204">
			<name x="432" y="-238">l4</name>
		</location>
		<location id="id22" x="442" y="-374">
			<name x="432" y="-408">l3</name>
			<label kind="invariant" x="374" y="-408">u &gt;= 4 &amp;&amp; u &lt;= 100</label>
		</location>
		<location id="id23" x="34" y="-34">
			<name x="24" y="-68">l0</name>
			<label kind="invariant" x="24" y="-17">x &lt;= 10</label>
		</location>
		<location id="id24" x="238" y="-204">
			<name x="228" y="-238">l1</name>
		</location>
		<init ref="id23"/>
		<transition>
			<source ref="id0"/>
			<target ref="id23"/>
			<label kind="synchronisation" x="-288" y="-51">c1?</label>
			<label kind="assignment" x="-288" y="-34">x = 0, y = 0, z = 0</label>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id6"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id1"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id12"/>
			<nail x="0" y="340"/>
		</transition>
		<transition>
			<source ref="id4"/>
			<target ref="id3"/>
			<label kind="guard" x="161" y="416">t &gt;= 10</label>
		</transition>
		<transition>
			<source ref="id5"/>
			<target ref="id4"/>
		</transition>
		<transition>
			<source ref="id13"/>
			<target ref="id5"/>
			<label kind="assignment" x="748" y="323">t = 0, u = 0, v = 0, w = 0</label>
		</transition>
		<transition>
			<source ref="id6"/>
			<target ref="id23"/>
			<label kind="synchronisation" x="34" y="68">c1?</label>
			<label kind="assignment" x="34" y="85">u = 0, v = 0, w = 0</label>
		</transition>
		<transition>
			<source ref="id23"/>
			<target ref="id22"/>
			<label kind="guard" x="52" y="-476">x - y &gt;= 10 &amp;&amp; z &lt;= 20 &amp;&amp; u == 3</label>
			<nail x="34" y="-442"/>
			<nail x="442" y="-442"/>
		</transition>
		<transition>
			<source ref="id7"/>
			<target ref="id6"/>
		</transition>
		<transition>
			<source ref="id8"/>
			<target ref="id7"/>
		</transition>
		<transition>
			<source ref="id9"/>
			<target ref="id8"/>
		</transition>
		<transition>
			<source ref="id10"/>
			<target ref="id9"/>
		</transition>
		<transition>
			<source ref="id11"/>
			<target ref="id10"/>
		</transition>
		<transition>
			<source ref="id12"/>
			<target ref="id11"/>
		</transition>
		<transition>
			<source ref="id13"/>
			<target ref="id12"/>
			<label kind="guard" x="562" y="238">x &gt;= 1</label>
		</transition>
		<transition>
			<source ref="id14"/>
			<target ref="id13"/>
			<label kind="assignment" x="748" y="119">x = 0, y = 0, z = 0</label>
		</transition>
		<transition>
			<source ref="id15"/>
			<target ref="id14"/>
			<label kind="assignment" x="630" y="34">x = 0</label>
		</transition>
		<transition>
			<source ref="id16"/>
			<target ref="id14"/>
			<label kind="guard" x="748" y="-119">t &lt;= 4</label>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id15"/>
			<nail x="510" y="34"/>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id16"/>
			<label kind="guard" x="510" y="-68">t - u &gt;= 4</label>
			<nail x="612" y="-34"/>
		</transition>
		<transition>
			<source ref="id17"/>
			<target ref="id16"/>
			<label kind="guard" x="637" y="-229">u - x &gt;= 10</label>
		</transition>
		<transition>
			<source ref="id18"/>
			<target ref="id16"/>
			<label kind="guard" x="630" y="-323">x == 10</label>
			<label kind="assignment" x="630" y="-289">t = 0</label>
		</transition>
		<transition>
			<source ref="id18"/>
			<target ref="id21"/>
			<label kind="guard" x="460" y="-323">y &gt;= 50</label>
		</transition>
		<transition>
			<source ref="id21"/>
			<target ref="id17"/>
			<label kind="synchronisation" x="510" y="-221">c1?</label>
		</transition>
		<transition>
			<source ref="id22"/>
			<target ref="id18"/>
		</transition>
		<transition>
			<source ref="id19"/>
			<target ref="id20"/>
			<label kind="guard" x="272" y="-51">t == 0 &amp;&amp; x &gt;= 5</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id19"/>
			<label kind="guard" x="212" y="-110">x - t == 3</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id22"/>
			<label kind="assignment" x="213" y="-391">x = 0, y = 0, z = 0</label>
			<nail x="238" y="-374"/>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id21"/>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id20"/>
			<label kind="guard" x="323" y="-136">t &gt;= 5</label>
		</transition>
		<transition>
			<source ref="id22"/>
			<target ref="id21"/>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id21"/>
			<label kind="guard" x="272" y="-229">x == 10 &amp;&amp; y == 10</label>
			<label kind="assignment" x="256" y="-204">w = 0</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id22"/>
			<label kind="guard" x="289" y="-340">u &gt;= 3 &amp;&amp; y &lt;= 4</label>
		</transition>
		<transition>
			<source ref="id23"/>
			<target ref="id24"/>
			<label kind="guard" x="85" y="-144">y &gt;= 20</label>
			<label kind="assignment" x="85" y="-110">z = 0,
x = 0</label>
		</transition>
	</template>
	<template>
		<name x="5" y="5">Template4</name>
		<declaration>// Place local declarations here.
clock x, y, z, t, u, v, w;</declaration>
		<location id="id0" x="-306" y="-34">
			<name x="-316" y="-68">l24</name>
		</location>
		<location id="id1" x="-306" y="204">
			<name x="-316" y="170">l23</name>
		</location>
		<location id="id2" x="-306" y="442">
			<name x="-316" y="408">l22</name>
		</location>
		<location id="id3" x="0" y="442">
			<name x="-10" y="408">l14</name>
		</location>
		<location id="id4" x="382" y="442">
			<name x="372" y="408">l13</name>
			<label kind="invariant" x="372" y="459">y &lt;= 10</label>
		</location>
		<location id="id5" x="748" y="442">
			<name x="738" y="408">l12</name>
			<label kind="invariant" x="738" y="459">x &lt;= 0 &amp;&amp; x &gt;= 0</label>
		</location>
		<location id="id6" x="34" y="204">
			<name x="24" y="170">l21</name>
		</location>
		<location id="id7" x="204" y="204">
			<name x="194" y="170">l20</name>
			<label kind="invariant" x="93" y="221">x &lt;= 20 &amp;&amp; y &lt;= 20 &amp;&amp; z &lt;= 20</label>
		</location>
		<location id="id8" x="204" y="34">
			<name x="194" y="0">l19</name>
		</location>
		<location id="id9" x="374" y="34">
			<name x="364" y="0">l18</name>
		</location>
		<location id="id10" x="374" y="204">
			<name x="364" y="170">l17</name>
		</location>
		<location id="id11" x="544" y="204">
			<name x="534" y="170">l16</name>
		</location>
		<location id="id12" x="544" y="340">
			<name x="534" y="306">l15</name>
		</location>
		<location id="id13" x="748" y="204">
			<name x="738" y="170">l11</name>
			<label kind="invariant" x="738" y="221">x &lt;= 0</label>
		</location>
		<location id="id14" x="748" y="34">
			<name x="738" y="0">l10</name>
			<label kind="invariant" x="738" y="51">x &lt;= 10</label>
		</location>
		<location id="id15" x="612" y="34">
			<name x="602" y="0">l8</name>
			<label kind="invariant" x="578" y="51">x &lt;= 100</label>
		</location>
		<location id="id16" x="748" y="-204">
			<name x="738" y="-238">l9</name>
		</location>
		<location id="id17" x="612" y="-204">
			<name x="602" y="-238">l7</name>
			<label kind="invariant" x="602" y="-187">t &gt;= 4</label>
		</location>
		<location id="id18" x="612" y="-374">
			<name x="602" y="-408">l6</name>
			<label kind="invariant" x="602" y="-357">y &lt;= 100</label>
		</location>
		<location id="id19" x="238" y="-34">
			<name x="228" y="-68">l2</name>
			<label kind="invariant" x="170" y="-25">w &gt;= 5 &amp;&amp; y &lt;= 100</label>
		</location>
		<location id="id20" x="442" y="-34">
			<name x="432" y="-68">l5</name>
			<label kind="invariant" x="408" y="-17">x &gt;= 40</label>
		</location>
		<location id="id21" x="442" y="-204">
			<name x="432" y="-238">l4</name>
		</location>
		<location id="id22" x="442" y="-374">
			<name x="432" y="-408">l3</name>
			<label kind="invariant" x="374" y="-408">u &gt;= 4 &amp;&amp; u &lt;= 100</label>
		</location>
		<location id="id23" x="34" y="-34">
			<name x="24" y="-68">l0</name>
			<label kind="invariant" x="24" y="-17">x &lt;= 10</label>
		</location>
		<location id="id24" x="238" y="-204">
			<name x="228" y="-238">l1</name>
		</location>
		<init ref="id23"/>
		<transition>
			<source ref="id0"/>
			<target ref="id23"/>
			<label kind="synchronisation" x="-288" y="-51">c1?</label>
			<label kind="assignment" x="-288" y="-34">x = 0, y = 0, z = 0</label>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id6"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id1"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id12"/>
			<nail x="0" y="340"/>
		</transition>
		<transition>
			<source ref="id4"/>
			<target ref="id3"/>
			<label kind="guard" x="161" y="416">t &gt;= 10</label>
		</transition>
		<transition>
			<source ref="id5"/>
			<target ref="id4"/>
		</transition>
		<transition>
			<source ref="id13"/>
			<target ref="id5"/>
			<label kind="assignment" x="748" y="323">t = 0, u = 0, v = 0, w = 0</label>
		</transition>
		<transition>
			<source ref="id6"/>
			<target ref="id23"/>
			<label kind="synchronisation" x="34" y="68">c1?</label>
			<label kind="assignment" x="34" y="85">u = 0, v = 0, w = 0</label>
		</transition>
		<transition>
			<source ref="id23"/>
			<target ref="id22"/>
			<label kind="guard" x="52" y="-476">x - y &gt;= 10 &amp;&amp; z &lt;= 20 &amp;&amp; u == 3</label>
			<nail x="34" y="-442"/>
			<nail x="442" y="-442"/>
		</transition>
		<transition>
			<source ref="id7"/>
			<target ref="id6"/>
		</transition>
		<transition>
			<source ref="id8"/>
			<target ref="id7"/>
		</transition>
		<transition>
			<source ref="id9"/>
			<target ref="id8"/>
		</transition>
		<transition>
			<source ref="id10"/>
			<target ref="id9"/>
		</transition>
		<transition>
			<source ref="id11"/>
			<target ref="id10"/>
		</transition>
		<transition>
			<source ref="id12"/>
			<target ref="id11"/>
		</transition>
		<transition>
			<source ref="id13"/>
			<target ref="id12"/>
			<label kind="guard" x="562" y="238">x &gt;= 1</label>
		</transition>
		<transition>
			<source ref="id14"/>
			<target ref="id13"/>
			<label kind="assignment" x="748" y="119">x = 0, y = 0, z = 0</label>
		</transition>
		<transition>
			<source ref="id15"/>
			<target ref="id14"/>
			<label kind="assignment" x="630" y="34">x = 0</label>
		</transition>
		<transition>
			<source ref="id16"/>
			<target ref="id14"/>
			<label kind="guard" x="748" y="-119">t &lt;= 4</label>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id15"/>
			<nail x="510" y="34"/>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id16"/>
			<label kind="guard" x="510" y="-68">t - u &gt;= 4</label>
			<nail x="612" y="-34"/>
		</transition>
		<transition>
			<source ref="id17"/>
			<target ref="id16"/>
			<label kind="guard" x="637" y="-229">u - x &gt;= 10</label>
		</transition>
		<transition>
			<source ref="id18"/>
			<target ref="id16"/>
			<label kind="guard" x="630" y="-323">x == 10</label>
			<label kind="assignment" x="630" y="-289">t = 0</label>
		</transition>
		<transition>
			<source ref="id18"/>
			<target ref="id21"/>
			<label kind="guard" x="460" y="-323">y &gt;= 50</label>
		</transition>
		<transition>
			<source ref="id21"/>
			<target ref="id17"/>
			<label kind="synchronisation" x="510" y="-221">c1?</label>
		</transition>
		<transition>
			<source ref="id22"/>
			<target ref="id18"/>
		</transition>
		<transition>
			<source ref="id19"/>
			<target ref="id20"/>
			<label kind="guard" x="272" y="-51">t == 0 &amp;&amp; x &gt;= 5</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id19"/>
			<label kind="guard" x="212" y="-110">x - t == 3</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id22"/>
			<label kind="assignment" x="213" y="-391">x = 0, y = 0, z = 0</label>
			<nail x="238" y="-374"/>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id21"/>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id20"/>
			<label kind="guard" x="323" y="-136">t &gt;= 5</label>
		</transition>
		<transition>
			<source ref="id22"/>
			<target ref="id21"/>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id21"/>
			<label kind="guard" x="272" y="-229">x == 10 &amp;&amp; y == 10</label>
			<label kind="assignment" x="256" y="-204">w = 0</label>
		</transition>
		<transition>
			<source ref="id24"/>
			<target ref="id22"/>
			<label kind="guard" x="289" y="-340">u &gt;= 3 &amp;&amp; y &lt;= 4</label>
		</transition>
		<transition>
			<source ref="id23"/>
			<target ref="id24"/>
			<label kind="guard" x="85" y="-144">y &gt;= 20</label>
			<label kind="assignment" x="85" y="-110">z = 0,
x = 0</label>
		</transition>
	</template>
	<system>// Place template instantiations here.
p1 = Template1();
p2 = Template2();
p3 = Template3();
p4 = Template4();
// List one or more processes to be composed into a system.
system p1, p2, p3, p4;
    </system>
	<queries>
		<query>
			<formula></formula>
			<comment></comment>
		</query>
	</queries>
</nta>
