<?xml version="1.0" encoding="UTF-8"?>
<Site BuildName="(empty)"
	BuildStamp="20261221-1833-Experimental"
	Name="(empty)"
	Generator="ctest-3.25.1"
	CompilerName=""
	CompilerVersion=""
	OSName="Linux"
	Hostname="vm"
	OSRelease="6.18.44-fc-v4990"
	OSVersion="#1 SMP PREEMPT_DYNAMIC @0"
	OSPlatform="x86_64"
	Is64Bits="1"
	VendorString="GenuineIntel"
	VendorID="Intel Corporation"
	FamilyID="6"
	ModelID="85"
	ProcessorCacheSize="36608"
	NumberOfLogicalCPU="2"
	NumberOfPhysicalCPU="2"
	TotalVirtualMemory="0"
	TotalPhysicalMemory="24105"
	LogicalProcessorsPerPhysical="1"
	ProcessorClockFrequency="1995.31"
	>
	<Testing>
		<StartDateTime>Dec 21 18:33 UTC</StartDateTime>
		<StartTestTime>1797878003</StartTestTime>
		<TestList/>
		<EndDateTime>Dec 21 18:33 UTC</EndDateTime>
		<EndTestTime>1797878003</EndTestTime>
		<ElapsedMinutes>0</ElapsedMinutes>
	</Testing>
</Site>
