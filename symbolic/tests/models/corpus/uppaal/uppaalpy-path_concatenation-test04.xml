<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>// Place global declarations here.</declaration>
	<template>
		<name x="5" y="5">Template</name>
		<declaration>// Place local declarations here.</declaration>
		<location id="id0" x="748" y="0">
			<name x="738" y="-34">l5</name>
		</location>
		<location id="id1" x="612" y="0">
			<name x="602" y="-34">l4</name>
		</location>
		<location id="id2" x="476" y="0">
			<name x="476" y="-34">l3</name>
		</location>
		<location id="id3" x="272" y="0">
			<name x="262" y="-34">l2</name>
		</location>
		<location id="id4" x="136" y="0">
			<name x="126" y="-34">l1</name>
		</location>
		<location id="id5" x="0" y="0">
			<name x="-10" y="-34">l0</name>
		</location>
		<init ref="id5"/>
		<transition>
			<source ref="id1"/>
			<target ref="id0"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id1"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
			<nail x="306" y="102"/>
			<nail x="442" y="102"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
			<nail x="340" y="68"/>
			<nail x="408" y="68"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
			<nail x="340" y="34"/>
			<nail x="408" y="34"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
			<nail x="306" y="-102"/>
			<nail x="442" y="-102"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
			<nail x="340" y="-34"/>
			<nail x="408" y="-34"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id2"/>
			<nail x="340" y="-68"/>
			<nail x="408" y="-68"/>
		</transition>
		<transition>
			<source ref="id4"/>
			<target ref="id3"/>
		</transition>
		<transition>
			<source ref="id5"/>
			<target ref="id4"/>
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
			<comment>l0 10 l1 9 l2
l3 1 l4 0 l5</comment>
		</query>
		<query>
			<formula></formula>
			<comment>0</comment>
		</query>
		<query>
			<formula></formula>
			<comment>7</comment>
		</query>
	</queries>
</nta>
