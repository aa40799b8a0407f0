<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>
<nta>
	<declaration>const int N = 3;                   // Number of threads
const int CORE = 1;               // Number of cores
const int WCET = 1;                // Scheduler worst-case execution time
const int EXEC = 1;                // Time of an operation


typedef int[1,N] pid_t;

broadcast chan go;                 // Initial synchronization
chan           run[pid_t];         // Thread start signal
chan           done;               // Thread stop signal
chan           ready[pid_t];       // Thread ready signal
chan           invoke_code[pid_t]; // Thread begin execution;
chan           return_code[pid_t]; // Thread end execution


  </declaration>
	<template>
		<name x="5" y="5">Scheduler</name>
		<declaration>clock execution_time;
pid_t pid := 1;
bool schedulable[pid_t];  // Tells if threads are schedulable or not
int[0,CORE] core; // Number of available cores

void initialize()
{
  core = CORE;
  for (i : pid_t) {
    schedulable[i] := false;
  }
}</declaration>
		<location id="id0" x="-102" y="238">
			<name x="-144" y="213">Wait</name>
		</location>
		<location id="id1" x="153" y="93">
			<name x="170" y="68">initial</name>
			<urgent/>
		</location>
		<location id="id2" x="153" y="-8">
			<name x="119" y="-34">Idle</name>
			<urgent/>
		</location>
		<location id="id3" x="-85" y="-93">
			<name x="-68" y="-127">Running</name>
			<label kind="invariant" x="-68" y="-110">execution_time &lt;= WCET</label>
		</location>
		<location id="id4" x="-85" y="-221">
			<name x="-59" y="-238">Schedule</name>
			<urgent/>
		</location>
		<init ref="id1"/>
		<transition>
			<source ref="id4"/>
			<target ref="id4"/>
			<label kind="synchronisation" x="-187" y="-229">done?</label>
			<label kind="assignment" x="-187" y="-212">core++</label>
			<nail x="-119" y="-187"/>
			<nail x="-136" y="-221"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id3"/>
			<label kind="synchronisation" x="-144" y="-34">done?</label>
			<label kind="assignment" x="-153" y="-17">core++</label>
			<nail x="-85" y="-34"/>
			<nail x="-119" y="-42"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id2"/>
			<label kind="synchronisation" x="187" y="-93">done?</label>
			<label kind="assignment" x="187" y="-76">core++</label>
			<nail x="161" y="-68"/>
			<nail x="195" y="-51"/>
		</transition>
		<transition>
			<source ref="id0"/>
			<target ref="id2"/>
			<label kind="synchronisation" x="-68" y="85">done?</label>
			<label kind="assignment" x="-85" y="102">core++</label>
			<nail x="-8" y="85"/>
		</transition>
		<transition>
			<source ref="id0"/>
			<target ref="id2"/>
			<label kind="select" x="-153" y="110">i : pid_t</label>
			<label kind="synchronisation" x="-161" y="127">ready[i]?</label>
			<label kind="assignment" x="-229" y="144">schedulable[i]:=true,
execution_time:=0</label>
			<nail x="-102" y="76"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id0"/>
			<label kind="guard" x="0" y="127">core==0</label>
			<nail x="68" y="144"/>
		</transition>
		<transition>
			<source ref="id4"/>
			<target ref="id2"/>
			<label kind="guard" x="161" y="-204">schedulable[pid]</label>
			<label kind="synchronisation" x="161" y="-187">run[pid]!</label>
			<label kind="assignment" x="161" y="-170">schedulable[pid]:=false,
core--</label>
			<nail x="153" y="-221"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id2"/>
			<label kind="select" x="212" y="-34">i : pid_t</label>
			<label kind="synchronisation" x="212" y="-17">ready[i]?</label>
			<label kind="assignment" x="212" y="0">schedulable[i] := true</label>
			<nail x="204" y="-25"/>
			<nail x="204" y="8"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id0"/>
			<label kind="guard" x="-51" y="238">forall (i : pid_t)
not schedulable[i]</label>
			<nail x="76" y="238"/>
		</transition>
		<transition>
			<source ref="id2"/>
			<target ref="id3"/>
			<label kind="guard" x="-34" y="-68">exists (i : pid_t)
schedulable[i] &amp;&amp; core&gt;0</label>
			<label kind="assignment" x="-34" y="-34">execution_time := 0</label>
			<nail x="-51" y="-8"/>
		</transition>
		<transition>
			<source ref="id1"/>
			<target ref="id2"/>
			<label kind="synchronisation" x="161" y="25">go!</label>
			<label kind="assignment" x="161" y="42">initialize()</label>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id4"/>
			<label kind="guard" x="-263" y="-170">execution_time==WCET</label>
			<label kind="assignment" x="-144" y="-153">pid:=1</label>
		</transition>
		<transition>
			<source ref="id4"/>
			<target ref="id4"/>
			<label kind="select" x="-51" y="-315">i : pid_t</label>
			<label kind="synchronisation" x="-51" y="-298">ready[i]?</label>
			<label kind="assignment" x="-51" y="-281">schedulable[i]:=true</label>
			<nail x="-68" y="-272"/>
			<nail x="-42" y="-255"/>
		</transition>
		<transition>
			<source ref="id3"/>
			<target ref="id3"/>
			<label kind="select" x="-204" y="-110">i : pid_t</label>
			<label kind="synchronisation" x="-212" y="-93">ready[i]?</label>
			<label kind="assignment" x="-289" y="-76">schedulable[i]:=true</label>
			<nail x="-144" y="-76"/>
			<nail x="-144" y="-110"/>
		</transition>
		<transition>
			<source ref="id4"/>
			<target ref="id4"/>
			<label kind="guard" x="-255" y="-306">not schedulable[pid]</label>
			<label kind="assignment" x="-221" y="-289">pid:=(pid%N)+1</label>
			<nail x="-127" y="-255"/>
			<nail x="-102" y="-272"/>
		</transition>
	</template>
	<template>
		<name>PeriodicThread</name>
		<parameter>pid_t tid</parameter>
		<declaration>clock released_time;

int  offset;          // Delay before thread becomes schedulable first time
int  deadline;        // Threads deadline
int  period;          // Threads period

void initialize()
{
  offset = 0;
  deadline = N*6 + tid  ;  // Deadlines are expected to increase with i (priorities &lt;=&gt; thread IDs)
  period = deadline + 2 ;
}</declaration>
		<location id="id5" x="-1377" y="-621">
			<name x="-1505" y="-630">Not_Schedulable</name>
		</location>
		<location id="id6" x="-1564" y="-484">
			<name x="-1615" y="-501">Done</name>
			<label kind="invariant" x="-1742" y="-484">released_time&lt;=period</label>
		</location>
		<location id="id7" x="-1462" y="-485">
			<name x="-1471" y="-518">Terminated</name>
			<urgent/>
		</location>
		<location id="id8" x="-1224" y="-485">
			<name x="-1207" y="-510">Running</name>
		</location>
		<location id="id9" x="-1224" y="-731">
			<name x="-1234" y="-765">Scheduled</name>
			<urgent/>
		</location>
		<location id="id10" x="-1377" y="-731">
			<name x="-1445" y="-765">Schedulable</name>
		</location>
		<location id="id11" x="-1564" y="-731">
			<name x="-1632" y="-739">Release</name>
			<urgent/>
		</location>
		<location id="id12" x="-1564" y="-807">
			<name x="-1683" y="-833">CheckForOffset</name>
			<label kind="invariant" x="-1742" y="-816">released_time &lt;= offset</label>
		</location>
		<location id="id13" x="-1564" y="-909">
			<name x="-1574" y="-943">initial</name>
			<urgent/>
		</location>
		<init ref="id13"/>
		<transition>
			<source ref="id5"/>
			<target ref="id5"/>
			<nail x="-1334" y="-654"/>
			<nail x="-1334" y="-620"/>
		</transition>
		<transition>
			<source ref="id10"/>
			<target ref="id9"/>
			<label kind="synchronisation" x="-1326" y="-731">run[tid]?</label>
		</transition>
		<transition>
			<source ref="id6"/>
			<target ref="id11"/>
			<label kind="guard" x="-1734" y="-612">released_time==period</label>
		</transition>
		<transition>
			<source ref="id8"/>
			<target ref="id5"/>
			<label kind="guard" x="-1462" y="-561">released_time&gt;deadline</label>
		</transition>
		<transition>
			<source ref="id10"/>
			<target ref="id5"/>
			<label kind="guard" x="-1547" y="-680">released_time&gt;deadline</label>
		</transition>
		<transition>
			<source ref="id7"/>
			<target ref="id6"/>
			<label kind="synchronisation" x="-1538" y="-484">done!</label>
		</transition>
		<transition>
			<source ref="id8"/>
			<target ref="id7"/>
			<label kind="guard" x="-1419" y="-484">released_time &lt;= deadline</label>
			<label kind="synchronisation" x="-1402" y="-467">return_code[tid]?</label>
		</transition>
		<transition>
			<source ref="id9"/>
			<target ref="id8"/>
			<label kind="synchronisation" x="-1215" y="-629">invoke_code[tid]!</label>
		</transition>
		<transition>
			<source ref="id11"/>
			<target ref="id10"/>
			<label kind="synchronisation" x="-1538" y="-731">ready[tid]!</label>
			<label kind="assignment" x="-1538" y="-714">released_time := 0</label>
		</transition>
		<transition>
			<source ref="id12"/>
			<target ref="id11"/>
			<label kind="guard" x="-1734" y="-782">released_time == offset</label>
		</transition>
		<transition>
			<source ref="id13"/>
			<target ref="id12"/>
			<label kind="synchronisation" x="-1556" y="-892">go?</label>
			<label kind="assignment" x="-1556" y="-875">released_time := 0,
initialize()</label>
		</transition>
	</template>
	<template>
		<name>Execution</name>
		<parameter>pid_t pid</parameter>
		<declaration>clock execution_time;
</declaration>
		<location id="id14" x="-195" y="-323">
			<name x="-205" y="-357">WaitingForRelease</name>
		</location>
		<location id="id15" x="-195" y="-221">
			<name x="-187" y="-246">Ready</name>
			<label kind="invariant" x="-178" y="-229">execution_time&lt;=EXEC</label>
		</location>
		<location id="id16" x="-195" y="-119">
			<name x="-178" y="-153">If</name>
			<label kind="invariant" x="-178" y="-136">execution_time&lt;=EXEC</label>
		</location>
		<location id="id17" x="-255" y="0">
			<name x="-314" y="-25">IfThen</name>
			<label kind="invariant" x="-416" y="-8">execution_time&lt;=EXEC</label>
		</location>
		<location id="id18" x="-136" y="0">
			<name x="-119" y="-25">IfElse</name>
			<label kind="invariant" x="-119" y="-8">execution_time&lt;=EXEC</label>
		</location>
		<location id="id19" x="-195" y="119">
			<name x="-178" y="102">IfEnd</name>
			<label kind="invariant" x="-178" y="119">execution_time&lt;=EXEC</label>
		</location>
		<location id="id20" x="-195" y="280">
			<name x="-255" y="263">Return</name>
			<label kind="invariant" x="-357" y="280">execution_time&lt;=EXEC</label>
		</location>
		<location id="id21" x="110" y="280">
			<name x="102" y="297">End</name>
			<label kind="invariant" x="8" y="314">execution_time&lt;=EXEC</label>
		</location>
		<init ref="id14"/>
		<transition>
			<source ref="id21"/>
			<target ref="id14"/>
			<label kind="guard" x="-68" y="-374">execution_time==EXEC</label>
			<label kind="synchronisation" x="-34" y="-357">return_code[pid]!</label>
			<label kind="assignment" x="-59" y="-340">execution_time=0</label>
			<nail x="110" y="-323"/>
		</transition>
		<transition>
			<source ref="id20"/>
			<target ref="id21"/>
			<label kind="guard" x="-144" y="280">execution_time==EXEC</label>
			<label kind="assignment" x="-110" y="297">execution_time=0</label>
		</transition>
		<transition>
			<source ref="id19"/>
			<target ref="id20"/>
			<label kind="guard" x="-195" y="187">execution_time==EXEC</label>
			<label kind="assignment" x="-195" y="199">execution_time=0</label>
		</transition>
		<transition>
			<source ref="id17"/>
			<target ref="id19"/>
			<label kind="guard" x="-382" y="34">execution_time==EXEC</label>
			<label kind="assignment" x="-340" y="51">execution_time=0</label>
		</transition>
		<transition>
			<source ref="id18"/>
			<target ref="id19"/>
			<label kind="guard" x="-153" y="34">execution_time==EXEC</label>
			<label kind="assignment" x="-161" y="51">execution_time=0</label>
		</transition>
		<transition>
			<source ref="id16"/>
			<target ref="id18"/>
			<label kind="guard" x="-165" y="-93">execution_time==EXEC</label>
			<label kind="assignment" x="-161" y="-76">execution_time=0</label>
		</transition>
		<transition>
			<source ref="id16"/>
			<target ref="id17"/>
			<label kind="guard" x="-365" y="-93">execution_time==EXEC</label>
			<label kind="assignment" x="-340" y="-76">execution_time=0</label>
		</transition>
		<transition>
			<source ref="id15"/>
			<target ref="id16"/>
			<label kind="guard" x="-195" y="-187">execution_time==EXEC</label>
			<label kind="assignment" x="-195" y="-170">execution_time=0</label>
		</transition>
		<transition>
			<source ref="id14"/>
			<target ref="id15"/>
			<label kind="synchronisation" x="-187" y="-289">invoke_code[pid]?</label>
			<label kind="assignment" x="-187" y="-272">execution_time=0</label>
		</transition>
	</template>
	<system>
// List one or more processes to be composed into a system.
system Scheduler, PeriodicThread, Execution;
    </system>
	<queries>
		<query>
			<formula>A[] not deadlock
			</formula>
			<comment>
			</comment>
		</query>
		<query>
			<formula>A[] forall (i : pid_t) not PeriodicThread(i).Not_Schedulable
			</formula>
			<comment>
			</comment>
		</query>
	</queries>
</nta>
