<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
<declaration>
//Inspired from UPPAAL model introduced in Section 5 in:
//Martin Wehrle, Sebastian Kupferschmid:
//Mcta: Heuristics and Search for Timed Systems. FORMATS 2012: 252-266
chan req_0;
chan gr_0;
chan rel_0;
chan req_1;
chan gr_1;
chan rel_1;
chan req_2;
chan gr_2;
chan rel_2;
chan req_3;
chan gr_3;
chan rel_3;
chan req_4;
chan gr_4;
chan rel_4;
chan req_5;
chan gr_5;
chan rel_5;
chan req_6;
chan gr_6;
chan rel_6;
chan req_7;
chan gr_7;
chan rel_7;
chan req_8;
chan gr_8;
chan rel_8;
chan req_9;
chan gr_9;
chan rel_9;
chan req_10;
chan gr_10;
chan rel_10;
chan req_11;
chan gr_11;
chan rel_11;
chan req_12;
chan gr_12;
chan rel_12;
chan req_13;
chan gr_13;
chan rel_13;
chan req_14;
chan gr_14;
chan rel_14;
</declaration>
<template>
		<name>Loop</name>
		<location id='id0'>
			<name>wait</name>
		</location>
		<location id='id1'>
			<name>request</name>
		</location>
		<location id='id2'>
			<name>release</name>
		</location>
		<init ref='id0'/>
		<transition>
			<source ref='id0'/>
			<target ref='id1'/>
			<label kind='synchronisation'>req_0?</label>
		</transition>
		<transition>
			<source ref='id1'/>
			<target ref='id2'/>
			<label kind='synchronisation'>gr_0!</label>
		</transition>
		<transition>
			<source ref='id2'/>
			<target ref='id0'/>
			<label kind='synchronisation'>rel_0?</label>
		</transition>
	</template>
<template>
<name>Arbiter_0</name>
		<location id='id3'>
			<name>wait</name>
		</location>
		<location id='id4'>
			<name>req_left1</name>
		</location>
		<location id='id5'>
			<name>req_left2</name>
		</location>
		<location id='id6'>
			<name>req_left3</name>
		</location>
		<location id='id7'>
			<name>req_right1</name>
		</location>
		<location id='id8'>
			<name>req_right2</name>
		</location>
		<location id='id9'>
			<name>req_right3</name>
		</location>
		<location id='id10'>
			<name>granted</name>
		</location>
		<location id='id11'>
			<name>release</name>
		</location>
		<location id='id12'>
			<name>req_second</name>
		</location>
		<location id='id13'>
			<name>release_up</name>
		</location>
		<init ref='id3'/>
		<transition>
			<source ref='id3'/>
			<target ref='id4'/>
			<label kind='synchronisation'>req_1?</label>
		</transition>
		<transition>
			<source ref='id3'/>
			<target ref='id7'/>
			<label kind='synchronisation'>req_2?</label>
		</transition>
		<transition>
			<source ref='id4'/>
			<target ref='id5'/>
			<label kind='synchronisation'>req_0!</label>
		</transition>
		<transition>
			<source ref='id7'/>
			<target ref='id8'/>
			<label kind='synchronisation'>req_0!</label>
		</transition>
		<transition>
			<source ref='id5'/>
			<target ref='id6'/>
			<label kind='synchronisation'>gr_0?</label>
		</transition>
		<transition>
			<source ref='id8'/>
			<target ref='id9'/>
			<label kind='synchronisation'>gr_0?</label>
		</transition>
		<transition>
			<source ref='id6'/>
			<target ref='id10'/>
			<label kind='synchronisation'>gr_1!</label>
		</transition>
		<transition>
			<source ref='id9'/>
			<target ref='id10'/>
			<label kind='synchronisation'>gr_2!</label>
		</transition>
		<transition>
			<source ref='id10'/>
			<target ref='id11'/>
			<label kind='synchronisation'>rel_1?</label>
		</transition>
		<transition>
			<source ref='id10'/>
			<target ref='id11'/>
			<label kind='synchronisation'>rel_2?</label>
		</transition>
		<transition>
			<source ref='id11'/>
			<target ref='id3'/>
			<label kind='synchronisation'>rel_0!</label>
		</transition>
		<transition>
			<source ref='id10'/>
			<target ref='id12'/>
			<label kind='synchronisation'>req_1?</label>
		</transition>
		<transition>
			<source ref='id10'/>
			<target ref='id12'/>
			<label kind='synchronisation'>req_2?</label>
		</transition>
		<transition>
			<source ref='id12'/>
			<target ref='id6'/>
			<label kind='synchronisation'>rel_2?</label>
		</transition>
		<transition>
			<source ref='id12'/>
			<target ref='id9'/>
			<label kind='synchronisation'>rel_1?</label>
		</transition>
		<transition>
			<source ref='id3'/>
			<target ref='id13'/>
			<label kind='synchronisation'>rel_1?</label>
		</transition>
		<transition>
			<source ref='id3'/>
			<target ref='id13'/>
			<label kind='synchronisation'>rel_2?</label>
		</transition>
		<transition>
			<source ref='id13'/>
			<target ref='id3'/>
			<label kind='synchronisation'>rel_0!</label>
		</transition>
</template>
<template>
<name>Arbiter_1</name>
		<location id='id14'>
			<name>wait</name>
		</location>
		<location id='id15'>
			<name>req_left1</name>
		</location>
		<location id='id16'>
			<name>req_left2</name>
		</location>
		<location id='id17'>
			<name>req_left3</name>
		</location>
		<location id='id18'>
			<name>req_right1</name>
		</location>
		<location id='id19'>
			<name>req_right2</name>
		</location>
		<location id='id20'>
			<name>req_right3</name>
		</location>
		<location id='id21'>
			<name>granted</name>
		</location>
		<location id='id22'>
			<name>release</name>
		</location>
		<location id='id23'>
			<name>req_second</name>
		</location>
		<location id='id24'>
			<name>release_up</name>
		</location>
		<init ref='id14'/>
		<transition>
			<source ref='id14'/>
			<target ref='id15'/>
			<label kind='synchronisation'>req_3?</label>
		</transition>
		<transition>
			<source ref='id14'/>
			<target ref='id18'/>
			<label kind='synchronisation'>req_4?</label>
		</transition>
		<transition>
			<source ref='id15'/>
			<target ref='id16'/>
			<label kind='synchronisation'>req_1!</label>
		</transition>
		<transition>
			<source ref='id18'/>
			<target ref='id19'/>
			<label kind='synchronisation'>req_1!</label>
		</transition>
		<transition>
			<source ref='id16'/>
			<target ref='id17'/>
			<label kind='synchronisation'>gr_1?</label>
		</transition>
		<transition>
			<source ref='id19'/>
			<target ref='id20'/>
			<label kind='synchronisation'>gr_1?</label>
		</transition>
		<transition>
			<source ref='id17'/>
			<target ref='id21'/>
			<label kind='synchronisation'>gr_3!</label>
		</transition>
		<transition>
			<source ref='id20'/>
			<target ref='id21'/>
			<label kind='synchronisation'>gr_4!</label>
		</transition>
		<transition>
			<source ref='id21'/>
			<target ref='id22'/>
			<label kind='synchronisation'>rel_3?</label>
		</transition>
		<transition>
			<source ref='id21'/>
			<target ref='id22'/>
			<label kind='synchronisation'>rel_4?</label>
		</transition>
		<transition>
			<source ref='id22'/>
			<target ref='id14'/>
			<label kind='synchronisation'>rel_1!</label>
		</transition>
		<transition>
			<source ref='id21'/>
			<target ref='id23'/>
			<label kind='synchronisation'>req_3?</label>
		</transition>
		<transition>
			<source ref='id21'/>
			<target ref='id23'/>
			<label kind='synchronisation'>req_4?</label>
		</transition>
		<transition>
			<source ref='id23'/>
			<target ref='id17'/>
			<label kind='synchronisation'>rel_4?</label>
		</transition>
		<transition>
			<source ref='id23'/>
			<target ref='id20'/>
			<label kind='synchronisation'>rel_3?</label>
		</transition>
		<transition>
			<source ref='id14'/>
			<target ref='id24'/>
			<label kind='synchronisation'>rel_3?</label>
		</transition>
		<transition>
			<source ref='id14'/>
			<target ref='id24'/>
			<label kind='synchronisation'>rel_4?</label>
		</transition>
		<transition>
			<source ref='id24'/>
			<target ref='id14'/>
			<label kind='synchronisation'>rel_1!</label>
		</transition>
</template>
<template>
<name>Arbiter_2</name>
		<location id='id25'>
			<name>wait</name>
		</location>
		<location id='id26'>
			<name>req_left1</name>
		</location>
		<location id='id27'>
			<name>req_left2</name>
		</location>
		<location id='id28'>
			<name>req_left3</name>
		</location>
		<location id='id29'>
			<name>req_right1</name>
		</location>
		<location id='id30'>
			<name>req_right2</name>
		</location>
		<location id='id31'>
			<name>req_right3</name>
		</location>
		<location id='id32'>
			<name>granted</name>
		</location>
		<location id='id33'>
			<name>release</name>
		</location>
		<location id='id34'>
			<name>req_second</name>
		</location>
		<location id='id35'>
			<name>release_up</name>
		</location>
		<init ref='id25'/>
		<transition>
			<source ref='id25'/>
			<target ref='id26'/>
			<label kind='synchronisation'>req_5?</label>
		</transition>
		<transition>
			<source ref='id25'/>
			<target ref='id29'/>
			<label kind='synchronisation'>req_6?</label>
		</transition>
		<transition>
			<source ref='id26'/>
			<target ref='id27'/>
			<label kind='synchronisation'>req_2!</label>
		</transition>
		<transition>
			<source ref='id29'/>
			<target ref='id30'/>
			<label kind='synchronisation'>req_2!</label>
		</transition>
		<transition>
			<source ref='id27'/>
			<target ref='id28'/>
			<label kind='synchronisation'>gr_2?</label>
		</transition>
		<transition>
			<source ref='id30'/>
			<target ref='id31'/>
			<label kind='synchronisation'>gr_2?</label>
		</transition>
		<transition>
			<source ref='id28'/>
			<target ref='id32'/>
			<label kind='synchronisation'>gr_5!</label>
		</transition>
		<transition>
			<source ref='id31'/>
			<target ref='id32'/>
			<label kind='synchronisation'>gr_6!</label>
		</transition>
		<transition>
			<source ref='id32'/>
			<target ref='id33'/>
			<label kind='synchronisation'>rel_5?</label>
		</transition>
		<transition>
			<source ref='id32'/>
			<target ref='id33'/>
			<label kind='synchronisation'>rel_6?</label>
		</transition>
		<transition>
			<source ref='id33'/>
			<target ref='id25'/>
			<label kind='synchronisation'>rel_2!</label>
		</transition>
		<transition>
			<source ref='id32'/>
			<target ref='id34'/>
			<label kind='synchronisation'>req_5?</label>
		</transition>
		<transition>
			<source ref='id32'/>
			<target ref='id34'/>
			<label kind='synchronisation'>req_6?</label>
		</transition>
		<transition>
			<source ref='id34'/>
			<target ref='id28'/>
			<label kind='synchronisation'>rel_6?</label>
		</transition>
		<transition>
			<source ref='id34'/>
			<target ref='id31'/>
			<label kind='synchronisation'>rel_5?</label>
		</transition>
		<transition>
			<source ref='id25'/>
			<target ref='id35'/>
			<label kind='synchronisation'>rel_5?</label>
		</transition>
		<transition>
			<source ref='id25'/>
			<target ref='id35'/>
			<label kind='synchronisation'>rel_6?</label>
		</transition>
		<transition>
			<source ref='id35'/>
			<target ref='id25'/>
			<label kind='synchronisation'>rel_2!</label>
		</transition>
</template>
<template>
<name>Arbiter_3</name>
		<location id='id36'>
			<name>wait</name>
		</location>
		<location id='id37'>
			<name>req_left1</name>
		</location>
		<location id='id38'>
			<name>req_left2</name>
		</location>
		<location id='id39'>
			<name>req_left3</name>
		</location>
		<location id='id40'>
			<name>req_right1</name>
		</location>
		<location id='id41'>
			<name>req_right2</name>
		</location>
		<location id='id42'>
			<name>req_right3</name>
		</location>
		<location id='id43'>
			<name>granted</name>
		</location>
		<location id='id44'>
			<name>release</name>
		</location>
		<location id='id45'>
			<name>req_second</name>
		</location>
		<location id='id46'>
			<name>release_up</name>
		</location>
		<init ref='id36'/>
		<transition>
			<source ref='id36'/>
			<target ref='id37'/>
			<label kind='synchronisation'>req_7?</label>
		</transition>
		<transition>
			<source ref='id36'/>
			<target ref='id40'/>
			<label kind='synchronisation'>req_8?</label>
		</transition>
		<transition>
			<source ref='id37'/>
			<target ref='id38'/>
			<label kind='synchronisation'>req_3!</label>
		</transition>
		<transition>
			<source ref='id40'/>
			<target ref='id41'/>
			<label kind='synchronisation'>req_3!</label>
		</transition>
		<transition>
			<source ref='id38'/>
			<target ref='id39'/>
			<label kind='synchronisation'>gr_3?</label>
		</transition>
		<transition>
			<source ref='id41'/>
			<target ref='id42'/>
			<label kind='synchronisation'>gr_3?</label>
		</transition>
		<transition>
			<source ref='id39'/>
			<target ref='id43'/>
			<label kind='synchronisation'>gr_7!</label>
		</transition>
		<transition>
			<source ref='id42'/>
			<target ref='id43'/>
			<label kind='synchronisation'>gr_8!</label>
		</transition>
		<transition>
			<source ref='id43'/>
			<target ref='id44'/>
			<label kind='synchronisation'>rel_7?</label>
		</transition>
		<transition>
			<source ref='id43'/>
			<target ref='id44'/>
			<label kind='synchronisation'>rel_8?</label>
		</transition>
		<transition>
			<source ref='id44'/>
			<target ref='id36'/>
			<label kind='synchronisation'>rel_3!</label>
		</transition>
		<transition>
			<source ref='id43'/>
			<target ref='id45'/>
			<label kind='synchronisation'>req_7?</label>
		</transition>
		<transition>
			<source ref='id43'/>
			<target ref='id45'/>
			<label kind='synchronisation'>req_8?</label>
		</transition>
		<transition>
			<source ref='id45'/>
			<target ref='id39'/>
			<label kind='synchronisation'>rel_8?</label>
		</transition>
		<transition>
			<source ref='id45'/>
			<target ref='id42'/>
			<label kind='synchronisation'>rel_7?</label>
		</transition>
		<transition>
			<source ref='id36'/>
			<target ref='id46'/>
			<label kind='synchronisation'>rel_7?</label>
		</transition>
		<transition>
			<source ref='id36'/>
			<target ref='id46'/>
			<label kind='synchronisation'>rel_8?</label>
		</transition>
		<transition>
			<source ref='id46'/>
			<target ref='id36'/>
			<label kind='synchronisation'>rel_3!</label>
		</transition>
</template>
<template>
<name>Arbiter_4</name>
		<location id='id47'>
			<name>wait</name>
		</location>
		<location id='id48'>
			<name>req_left1</name>
		</location>
		<location id='id49'>
			<name>req_left2</name>
		</location>
		<location id='id50'>
			<name>req_left3</name>
		</location>
		<location id='id51'>
			<name>req_right1</name>
		</location>
		<location id='id52'>
			<name>req_right2</name>
		</location>
		<location id='id53'>
			<name>req_right3</name>
		</location>
		<location id='id54'>
			<name>granted</name>
		</location>
		<location id='id55'>
			<name>release</name>
		</location>
		<location id='id56'>
			<name>req_second</name>
		</location>
		<location id='id57'>
			<name>release_up</name>
		</location>
		<init ref='id47'/>
		<transition>
			<source ref='id47'/>
			<target ref='id48'/>
			<label kind='synchronisation'>req_9?</label>
		</transition>
		<transition>
			<source ref='id47'/>
			<target ref='id51'/>
			<label kind='synchronisation'>req_10?</label>
		</transition>
		<transition>
			<source ref='id48'/>
			<target ref='id49'/>
			<label kind='synchronisation'>req_4!</label>
		</transition>
		<transition>
			<source ref='id51'/>
			<target ref='id52'/>
			<label kind='synchronisation'>req_4!</label>
		</transition>
		<transition>
			<source ref='id49'/>
			<target ref='id50'/>
			<label kind='synchronisation'>gr_4?</label>
		</transition>
		<transition>
			<source ref='id52'/>
			<target ref='id53'/>
			<label kind='synchronisation'>gr_4?</label>
		</transition>
		<transition>
			<source ref='id50'/>
			<target ref='id54'/>
			<label kind='synchronisation'>gr_9!</label>
		</transition>
		<transition>
			<source ref='id53'/>
			<target ref='id54'/>
			<label kind='synchronisation'>gr_10!</label>
		</transition>
		<transition>
			<source ref='id54'/>
			<target ref='id55'/>
			<label kind='synchronisation'>rel_9?</label>
		</transition>
		<transition>
			<source ref='id54'/>
			<target ref='id55'/>
			<label kind='synchronisation'>rel_10?</label>
		</transition>
		<transition>
			<source ref='id55'/>
			<target ref='id47'/>
			<label kind='synchronisation'>rel_4!</label>
		</transition>
		<transition>
			<source ref='id54'/>
			<target ref='id56'/>
			<label kind='synchronisation'>req_9?</label>
		</transition>
		<transition>
			<source ref='id54'/>
			<target ref='id56'/>
			<label kind='synchronisation'>req_10?</label>
		</transition>
		<transition>
			<source ref='id56'/>
			<target ref='id50'/>
			<label kind='synchronisation'>rel_10?</label>
		</transition>
		<transition>
			<source ref='id56'/>
			<target ref='id53'/>
			<label kind='synchronisation'>rel_9?</label>
		</transition>
		<transition>
			<source ref='id47'/>
			<target ref='id57'/>
			<label kind='synchronisation'>rel_9?</label>
		</transition>
		<transition>
			<source ref='id47'/>
			<target ref='id57'/>
			<label kind='synchronisation'>rel_10?</label>
		</transition>
		<transition>
			<source ref='id57'/>
			<target ref='id47'/>
			<label kind='synchronisation'>rel_4!</label>
		</transition>
</template>
<template>
<name>Arbiter_5</name>
		<location id='id58'>
			<name>wait</name>
		</location>
		<location id='id59'>
			<name>req_left1</name>
		</location>
		<location id='id60'>
			<name>req_left2</name>
		</location>
		<location id='id61'>
			<name>req_left3</name>
		</location>
		<location id='id62'>
			<name>req_right1</name>
		</location>
		<location id='id63'>
			<name>req_right2</name>
		</location>
		<location id='id64'>
			<name>req_right3</name>
		</location>
		<location id='id65'>
			<name>granted</name>
		</location>
		<location id='id66'>
			<name>release</name>
		</location>
		<location id='id67'>
			<name>req_second</name>
		</location>
		<location id='id68'>
			<name>release_up</name>
		</location>
		<init ref='id58'/>
		<transition>
			<source ref='id58'/>
			<target ref='id59'/>
			<label kind='synchronisation'>req_11?</label>
		</transition>
		<transition>
			<source ref='id58'/>
			<target ref='id62'/>
			<label kind='synchronisation'>req_12?</label>
		</transition>
		<transition>
			<source ref='id59'/>
			<target ref='id60'/>
			<label kind='synchronisation'>req_5!</label>
		</transition>
		<transition>
			<source ref='id62'/>
			<target ref='id63'/>
			<label kind='synchronisation'>req_5!</label>
		</transition>
		<transition>
			<source ref='id60'/>
			<target ref='id61'/>
			<label kind='synchronisation'>gr_5?</label>
		</transition>
		<transition>
			<source ref='id63'/>
			<target ref='id64'/>
			<label kind='synchronisation'>gr_5?</label>
		</transition>
		<transition>
			<source ref='id61'/>
			<target ref='id65'/>
			<label kind='synchronisation'>gr_11!</label>
		</transition>
		<transition>
			<source ref='id64'/>
			<target ref='id65'/>
			<label kind='synchronisation'>gr_12!</label>
		</transition>
		<transition>
			<source ref='id65'/>
			<target ref='id66'/>
			<label kind='synchronisation'>rel_11?</label>
		</transition>
		<transition>
			<source ref='id65'/>
			<target ref='id66'/>
			<label kind='synchronisation'>rel_12?</label>
		</transition>
		<transition>
			<source ref='id66'/>
			<target ref='id58'/>
			<label kind='synchronisation'>rel_5!</label>
		</transition>
		<transition>
			<source ref='id65'/>
			<target ref='id67'/>
			<label kind='synchronisation'>req_11?</label>
		</transition>
		<transition>
			<source ref='id65'/>
			<target ref='id67'/>
			<label kind='synchronisation'>req_12?</label>
		</transition>
		<transition>
			<source ref='id67'/>
			<target ref='id61'/>
			<label kind='synchronisation'>rel_12?</label>
		</transition>
		<transition>
			<source ref='id67'/>
			<target ref='id64'/>
			<label kind='synchronisation'>rel_11?</label>
		</transition>
		<transition>
			<source ref='id58'/>
			<target ref='id68'/>
			<label kind='synchronisation'>rel_11?</label>
		</transition>
		<transition>
			<source ref='id58'/>
			<target ref='id68'/>
			<label kind='synchronisation'>rel_12?</label>
		</transition>
		<transition>
			<source ref='id68'/>
			<target ref='id58'/>
			<label kind='synchronisation'>rel_5!</label>
		</transition>
</template>
<template>
<name>Arbiter_6</name>
		<location id='id69'>
			<name>wait</name>
		</location>
		<location id='id70'>
			<name>req_left1</name>
		</location>
		<location id='id71'>
			<name>req_left2</name>
		</location>
		<location id='id72'>
			<name>req_left3</name>
		</location>
		<location id='id73'>
			<name>req_right1</name>
		</location>
		<location id='id74'>
			<name>req_right2</name>
		</location>
		<location id='id75'>
			<name>req_right3</name>
		</location>
		<location id='id76'>
			<name>granted</name>
		</location>
		<location id='id77'>
			<name>release</name>
		</location>
		<location id='id78'>
			<name>req_second</name>
		</location>
		<location id='id79'>
			<name>release_up</name>
		</location>
		<init ref='id69'/>
		<transition>
			<source ref='id69'/>
			<target ref='id70'/>
			<label kind='synchronisation'>req_13?</label>
		</transition>
		<transition>
			<source ref='id69'/>
			<target ref='id73'/>
			<label kind='synchronisation'>req_14?</label>
		</transition>
		<transition>
			<source ref='id70'/>
			<target ref='id71'/>
			<label kind='synchronisation'>req_6!</label>
		</transition>
		<transition>
			<source ref='id73'/>
			<target ref='id74'/>
			<label kind='synchronisation'>req_6!</label>
		</transition>
		<transition>
			<source ref='id71'/>
			<target ref='id72'/>
			<label kind='synchronisation'>gr_6?</label>
		</transition>
		<transition>
			<source ref='id74'/>
			<target ref='id75'/>
			<label kind='synchronisation'>gr_6?</label>
		</transition>
		<transition>
			<source ref='id72'/>
			<target ref='id76'/>
			<label kind='synchronisation'>gr_13!</label>
		</transition>
		<transition>
			<source ref='id75'/>
			<target ref='id76'/>
			<label kind='synchronisation'>gr_14!</label>
		</transition>
		<transition>
			<source ref='id76'/>
			<target ref='id77'/>
			<label kind='synchronisation'>rel_13?</label>
		</transition>
		<transition>
			<source ref='id76'/>
			<target ref='id77'/>
			<label kind='synchronisation'>rel_14?</label>
		</transition>
		<transition>
			<source ref='id77'/>
			<target ref='id69'/>
			<label kind='synchronisation'>rel_6!</label>
		</transition>
		<transition>
			<source ref='id76'/>
			<target ref='id78'/>
			<label kind='synchronisation'>req_13?</label>
		</transition>
		<transition>
			<source ref='id76'/>
			<target ref='id78'/>
			<label kind='synchronisation'>req_14?</label>
		</transition>
		<transition>
			<source ref='id78'/>
			<target ref='id72'/>
			<label kind='synchronisation'>rel_14?</label>
		</transition>
		<transition>
			<source ref='id78'/>
			<target ref='id75'/>
			<label kind='synchronisation'>rel_13?</label>
		</transition>
		<transition>
			<source ref='id69'/>
			<target ref='id79'/>
			<label kind='synchronisation'>rel_13?</label>
		</transition>
		<transition>
			<source ref='id69'/>
			<target ref='id79'/>
			<label kind='synchronisation'>rel_14?</label>
		</transition>
		<transition>
			<source ref='id79'/>
			<target ref='id69'/>
			<label kind='synchronisation'>rel_6!</label>
		</transition>
</template>
<template>
<name>Client_0</name>
		<location id='id80'>
			<name>idle</name>
		</location>
		<location id='id81'>
			<name>wait</name>
		</location>
		<location id='id82'>
			<name>work</name>
		</location>
		<location id='id83'>
			<name>bounce</name>
		</location>
		<init ref='id80'/>
<transition>
			<source ref='id80'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_7!</label>
		</transition>
<transition>
			<source ref='id80'/>
			<target ref='id81'/>
			<label kind='synchronisation'>req_7!</label>
		</transition>
		<transition>
			<source ref='id81'/>
			<target ref='id82'/>
			<label kind='synchronisation'>gr_7?</label>
		</transition>
		<transition>
			<source ref='id82'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_7!</label>
		</transition>
		<transition>
			<source ref='id80'/>
			<target ref='id83'/>
			<label kind='synchronisation'>gr_7?</label>
		</transition>
		<transition>
			<source ref='id83'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_7!</label>
		</transition>
</template>
<template>
<name>Client_1</name>
		<location id='id80'>
			<name>idle</name>
		</location>
		<location id='id81'>
			<name>wait</name>
		</location>
		<location id='id82'>
			<name>work</name>
		</location>
		<location id='id83'>
			<name>bounce</name>
		</location>
		<init ref='id80'/>
<transition>
			<source ref='id80'/>
			<target ref='id81'/>
			<label kind='synchronisation'>req_8!</label>
		</transition>
		<transition>
			<source ref='id81'/>
			<target ref='id82'/>
			<label kind='synchronisation'>gr_8?</label>
		</transition>
		<transition>
			<source ref='id82'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_8!</label>
		</transition>
		<transition>
			<source ref='id80'/>
			<target ref='id83'/>
			<label kind='synchronisation'>gr_8?</label>
		</transition>
		<transition>
			<source ref='id83'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_8!</label>
		</transition>
</template>
<template>
<name>Client_2</name>
		<location id='id80'>
			<name>idle</name>
		</location>
		<location id='id81'>
			<name>wait</name>
		</location>
		<location id='id82'>
			<name>work</name>
		</location>
		<location id='id83'>
			<name>bounce</name>
		</location>
		<init ref='id80'/>
<transition>
			<source ref='id80'/>
			<target ref='id81'/>
			<label kind='synchronisation'>req_9!</label>
		</transition>
		<transition>
			<source ref='id81'/>
			<target ref='id82'/>
			<label kind='synchronisation'>gr_9?</label>
		</transition>
		<transition>
			<source ref='id82'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_9!</label>
		</transition>
		<transition>
			<source ref='id80'/>
			<target ref='id83'/>
			<label kind='synchronisation'>gr_9?</label>
		</transition>
		<transition>
			<source ref='id83'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_9!</label>
		</transition>
</template>
<template>
<name>Client_3</name>
		<location id='id80'>
			<name>idle</name>
		</location>
		<location id='id81'>
			<name>wait</name>
		</location>
		<location id='id82'>
			<name>work</name>
		</location>
		<location id='id83'>
			<name>bounce</name>
		</location>
		<init ref='id80'/>
<transition>
			<source ref='id80'/>
			<target ref='id81'/>
			<label kind='synchronisation'>req_10!</label>
		</transition>
		<transition>
			<source ref='id81'/>
			<target ref='id82'/>
			<label kind='synchronisation'>gr_10?</label>
		</transition>
		<transition>
			<source ref='id82'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_10!</label>
		</transition>
		<transition>
			<source ref='id80'/>
			<target ref='id83'/>
			<label kind='synchronisation'>gr_10?</label>
		</transition>
		<transition>
			<source ref='id83'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_10!</label>
		</transition>
</template>
<template>
<name>Client_4</name>
		<location id='id80'>
			<name>idle</name>
		</location>
		<location id='id81'>
			<name>wait</name>
		</location>
		<location id='id82'>
			<name>work</name>
		</location>
		<location id='id83'>
			<name>bounce</name>
		</location>
		<init ref='id80'/>
<transition>
			<source ref='id80'/>
			<target ref='id81'/>
			<label kind='synchronisation'>req_11!</label>
		</transition>
		<transition>
			<source ref='id81'/>
			<target ref='id82'/>
			<label kind='synchronisation'>gr_11?</label>
		</transition>
		<transition>
			<source ref='id82'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_11!</label>
		</transition>
		<transition>
			<source ref='id80'/>
			<target ref='id83'/>
			<label kind='synchronisation'>gr_11?</label>
		</transition>
		<transition>
			<source ref='id83'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_11!</label>
		</transition>
</template>
<template>
<name>Client_5</name>
		<location id='id80'>
			<name>idle</name>
		</location>
		<location id='id81'>
			<name>wait</name>
		</location>
		<location id='id82'>
			<name>work</name>
		</location>
		<location id='id83'>
			<name>bounce</name>
		</location>
		<init ref='id80'/>
<transition>
			<source ref='id80'/>
			<target ref='id81'/>
			<label kind='synchronisation'>req_12!</label>
		</transition>
		<transition>
			<source ref='id81'/>
			<target ref='id82'/>
			<label kind='synchronisation'>gr_12?</label>
		</transition>
		<transition>
			<source ref='id82'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_12!</label>
		</transition>
		<transition>
			<source ref='id80'/>
			<target ref='id83'/>
			<label kind='synchronisation'>gr_12?</label>
		</transition>
		<transition>
			<source ref='id83'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_12!</label>
		</transition>
</template>
<template>
<name>Client_6</name>
		<location id='id80'>
			<name>idle</name>
		</location>
		<location id='id81'>
			<name>wait</name>
		</location>
		<location id='id82'>
			<name>work</name>
		</location>
		<location id='id83'>
			<name>bounce</name>
		</location>
		<init ref='id80'/>
<transition>
			<source ref='id80'/>
			<target ref='id81'/>
			<label kind='synchronisation'>req_13!</label>
		</transition>
		<transition>
			<source ref='id81'/>
			<target ref='id82'/>
			<label kind='synchronisation'>gr_13?</label>
		</transition>
		<transition>
			<source ref='id82'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_13!</label>
		</transition>
		<transition>
			<source ref='id80'/>
			<target ref='id83'/>
			<label kind='synchronisation'>gr_13?</label>
		</transition>
		<transition>
			<source ref='id83'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_13!</label>
		</transition>
</template>
<template>
<name>Client_7</name>
		<location id='id80'>
			<name>idle</name>
		</location>
		<location id='id81'>
			<name>wait</name>
		</location>
		<location id='id82'>
			<name>work</name>
		</location>
		<location id='id83'>
			<name>bounce</name>
		</location>
		<init ref='id80'/>
<transition>
			<source ref='id80'/>
			<target ref='id81'/>
			<label kind='synchronisation'>req_14!</label>
		</transition>
		<transition>
			<source ref='id81'/>
			<target ref='id82'/>
			<label kind='synchronisation'>gr_14?</label>
		</transition>
		<transition>
			<source ref='id82'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_14!</label>
		</transition>
		<transition>
			<source ref='id80'/>
			<target ref='id83'/>
			<label kind='synchronisation'>gr_14?</label>
		</transition>
		<transition>
			<source ref='id83'/>
			<target ref='id80'/>
			<label kind='synchronisation'>rel_14!</label>
		</transition>
</template>
<system>
system Loop, 
Arbiter_0, 
Arbiter_1, 
Arbiter_2, 
Arbiter_3, 
Arbiter_4, 
Arbiter_5, 
Arbiter_6, 
Client_0, 
Client_1, 
Client_2, 
Client_3, 
Client_4, 
Client_5, 
Client_6, 
Client_7;
</system>
	<queries>
		<query>
			<formula>E&lt;&gt; Client_1.work and Client_2.work</formula>
			<comment></comment>
		</query>
	</queries>
</nta>
