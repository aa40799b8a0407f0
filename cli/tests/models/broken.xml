<?xml version="1.0" encoding="utf-8"?>
<nta>
	<declaration>int id;</declaration>
	<template>
		<name>P</name>
		<location id="id0"><name>A</name></location>
		<init ref="id0"/>
		<transition>
			<source ref="id0"/>
			<target ref="id0"/>
			<label kind="guard">id == </label>
		</transition>
	</template>
	<system>system P;</system>
</nta>
