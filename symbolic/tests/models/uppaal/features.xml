<?xml version="1.0" encoding="utf-8"?>
<nta>
	<declaration>/* Every declaration construct clocksmith reads. */
const int N = 2;
typedef int[0, N - 1] id_t;
int counter;                 // UPPAAL's default range, -32768..32767
int[0,5] total = 0;
bool flags[N] = {true, false};
int[0,2] slots[N];
int[0,5] w[3] = {1, 2, 3};
const int T[4] = {0, 1, 4, 9};
bool busy = false;
int[-1,2] last_sum;
chan go[N];
broadcast chan reset_all;
urgent chan hurry;
chan done;

int square(int v) { return T[v]; }

int sum_slots() {
    int s = 0;
    int i;
    for (i = 0; i &lt; N; i++) {
        s += slots[i] &gt; 0 ? 1 : 0;
    }
    return i == N ? s : -1;
}

void bump(id_t who) {
    if (slots[who] &lt; 2) slots[who]++;
    else {
        slots[who] = 0;
        total -= 0;
    }
    for (k : id_t) {
        flags[k] = not flags[k] or false;
    }
}

bool ok(int v) { return v &gt;= 0 and (v &lt; 10 imply true); }</declaration>
	<template>
		<name>Worker</name>
		<parameter>const id_t me</parameter>
		<declaration>clock x;
int[0,1] rounds = 0;</declaration>
		<location id="i0"><name>Idle</name><label kind="invariant">x &lt;= 3</label></location>
		<location id="i1"><name>Busy</name></location>
		<location id="i2"><name>Finish</name><committed/></location>
		<init ref="i0"/>
		<transition>
			<source ref="i0"/><target ref="i1"/>
			<label kind="guard">x &lt;= 3 &amp;&amp; ok(total)</label>
			<label kind="synchronisation">go[me]?</label>
			<label kind="assignment">x = 0, bump(me)</label>
		</transition>
		<transition>
			<source ref="i1"/><target ref="i2"/>
			<label kind="synchronisation">done!</label>
			<label kind="assignment">total = total &lt; 5 ? total + 1 : total, counter--</label>
		</transition>
		<transition>
			<source ref="i2"/><target ref="i0"/>
			<label kind="assignment">rounds = (rounds + 1) % 2, x = 0</label>
		</transition>
		<transition>
			<source ref="i0"/><target ref="i0"/>
			<label kind="synchronisation">reset_all?</label>
			<label kind="assignment">x = 0</label>
		</transition>
	</template>
	<template>
		<name>Boss</name>
		<location id="b0"><name>Start</name></location>
		<location id="b1"><name>Pick</name><urgent/></location>
		<location id="b2"><name>Wait</name></location>
		<location id="b3"><name>Hurried</name></location>
		<init ref="b0"/>
		<transition>
			<source ref="b0"/><target ref="b1"/>
			<label kind="guard">counter &lt; 2 &amp;&amp; !busy</label>
		</transition>
		<transition>
			<source ref="b1"/><target ref="b2"/>
			<label kind="select">i : id_t</label>
			<label kind="synchronisation">go[i]!</label>
			<label kind="assignment">counter += 2, busy = true, w[i + 1] = square(i + 1)</label>
		</transition>
		<transition>
			<source ref="b2"/><target ref="b0"/>
			<label kind="synchronisation">done?</label>
			<label kind="assignment">busy = false, --counter</label>
		</transition>
		<transition>
			<source ref="b0"/><target ref="b0"/>
			<label kind="guard">total &gt;= 3</label>
			<label kind="synchronisation">reset_all!</label>
			<label kind="assignment">total = 0, last_sum = sum_slots()</label>
		</transition>
		<transition>
			<source ref="b0"/><target ref="b3"/>
			<label kind="guard">total == 5</label>
			<label kind="synchronisation">hurry!</label>
		</transition>
	</template>
	<template>
		<name>Helper</name>
		<location id="h0"><name>H</name></location>
		<init ref="h0"/>
		<transition>
			<source ref="h0"/><target ref="h0"/>
			<label kind="synchronisation">hurry?</label>
		</transition>
	</template>
	<system>// Named instances, then the system line.
Left = Worker(0);
Right = Worker(N - 1);
system Left, Right, Boss, Helper;</system>
	<queries>
		<query><formula>A[] not (Left.Busy and Right.Busy)</formula><comment>One worker at a time.</comment></query>
		<query><formula>E&lt;&gt; total == 3</formula><comment/></query>
		<query><formula>A[] counter &gt;= 0 and counter &lt;= 2</formula><comment/></query>
		<query><formula>E&lt;&gt; Boss.Hurried</formula><comment>The reset at 3 is not forced, so total can reach 5.</comment></query>
		<query><formula>A[] (Left.Finish imply E&lt;&gt; Left.Idle)</formula><comment>Nested: not expressible in UPPAAL.</comment></query>
		<query><formula>Boss.Wait --&gt; Boss.Start</formula><comment/></query>
		<query><formula>A[] not deadlock</formula><comment/></query>
		<query><formula>E&lt;&gt; slots[0] == 2 &amp;&amp; !flags[0]</formula><comment/></query>
		<query><formula>E&lt;&gt; Left.rounds == 1 &amp;&amp; Right.rounds == 0</formula><comment/></query>
		<query><formula>A[] last_sum &gt;= 0</formula><comment>After `for (i = 0; i &lt; N; i++)`, i == N.</comment></query>
		<query><formula>E&lt;&gt; last_sum &gt; 0</formula><comment/></query>
	</queries>
</nta>
