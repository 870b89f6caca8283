<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="83"
	failures="13"
	disabled="13"
	skipped="0"
	hostname=""
	time="596"
	timestamp="2026-12-18T16:53:15"
	>
	<testcase name="Neighbours.MatchBruteForceIncludingPeriodicImages" classname="Neighbours.MatchBruteForceIncludingPeriodicImages" time="0.0147222" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Neighbours.MatchBruteForceIncludingPeriodicImages
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Neighbours
[ RUN      ] Neighbours.MatchBruteForceIncludingPeriodicImages
[       OK ] Neighbours.MatchBruteForceIncludingPeriodicImages (6 ms)
[----------] 1 test from Neighbours (6 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (6 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DemSystem.ElasticGasConservesEnergy" classname="DemSystem.ElasticGasConservesEnergy" time="0.495703" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DemSystem.ElasticGasConservesEnergy
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DemSystem
[ RUN      ] DemSystem.ElasticGasConservesEnergy
elastic gas: max relative energy error 1.77e-07, up to 106 contacts at once
[       OK ] DemSystem.ElasticGasConservesEnergy (483 ms)
[----------] 1 test from DemSystem (483 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (484 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DemSystem.MomentumIsConservedWithoutWalls" classname="DemSystem.MomentumIsConservedWithoutWalls" time="0.2972" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DemSystem.MomentumIsConservedWithoutWalls
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DemSystem
[ RUN      ] DemSystem.MomentumIsConservedWithoutWalls
[       OK ] DemSystem.MomentumIsConservedWithoutWalls (286 ms)
[----------] 1 test from DemSystem (286 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (287 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DemSystem.SphereSettlesInTheSecondaryMinimum" classname="DemSystem.SphereSettlesInTheSecondaryMinimum" time="0.674734" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DemSystem.SphereSettlesInTheSecondaryMinimum
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DemSystem
[ RUN      ] DemSystem.SphereSettlesInTheSecondaryMinimum
[       OK ] DemSystem.SphereSettlesInTheSecondaryMinimum (663 ms)
[----------] 1 test from DemSystem (664 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (664 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="dem.agrees_with_liggghts" classname="dem.agrees_with_liggghts" time="12.2337" status="run">
		<system-out>largest position difference 3.22e-05 of a radius (limit 1e-03)
</system-out>
	</testcase>
	<testcase name="MachExtremes.TaylorGreenDecayRate" classname="MachExtremes.TaylorGreenDecayRate" time="0.428313" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MachExtremes.TaylorGreenDecayRate
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MachExtremes
[ RUN      ] MachExtremes.TaylorGreenDecayRate
Mach 0.05: decay rate error -9.582e-05, mass drift 6.4e-12
/work/main/tests/stability/test_fluid_extremes.cpp:97: Failure
Expected: (d.mass_drift) &lt; (1e-12), actual: 6.3678e-12 vs 1e-12
Mach 0.050000000000000003
Mach 0.15: decay rate error -6.708e-04, mass drift 7.2e-11
/work/main/tests/stability/test_fluid_extremes.cpp:97: Failure
Expected: (d.mass_drift) &lt; (1e-12), actual: 7.24721e-11 vs 1e-12
Mach 0.14999999999999999
Mach 0.30: decay rate error -2.623e-03, mass drift 2.3e-10
/work/main/tests/stability/test_fluid_extremes.cpp:97: Failure
Expected: (d.mass_drift) &lt; (1e-12), actual: 2.28459e-10 vs 1e-12
Mach 0.29999999999999999
[  FAILED  ] MachExtremes.TaylorGreenDecayRate (418 ms)
[----------] 1 test from MachExtremes (418 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (419 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] MachExtremes.TaylorGreenDecayRate

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="LongRun.ClosedBoxMassDriftOverAMillionSteps" classname="LongRun.ClosedBoxMassDriftOverAMillionSteps" time="11.3771" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = LongRun.ClosedBoxMassDriftOverAMillionSteps
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from LongRun
[ RUN      ] LongRun.ClosedBoxMassDriftOverAMillionSteps
10^6 steps: relative mass drift 5.14e-12, largest velocity 3.467e-11
[       OK ] LongRun.ClosedBoxMassDriftOverAMillionSteps (11364 ms)
[----------] 1 test from LongRun (11364 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (11364 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Tau/TauExtremes.PoiseuilleStaysExact/0.501" classname="Tau/TauExtremes.PoiseuilleStaysExact/0.501" time="17.2867" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Tau/TauExtremes.PoiseuilleStaysExact/0
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Tau/TauExtremes
[ RUN      ] Tau/TauExtremes.PoiseuilleStaysExact/0
tau 0.501: max deviation from the parabola 2.20e-05 of the peak
/work/main/tests/stability/test_fluid_extremes.cpp:49: Failure
Expected: (err) &lt; (1e-9), actual: 2.20141e-05 vs 1e-09
[  FAILED  ] Tau/TauExtremes.PoiseuilleStaysExact/0, where GetParam() = 0.501 (17278 ms)
[----------] 1 test from Tau/TauExtremes (17278 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (17278 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] Tau/TauExtremes.PoiseuilleStaysExact/0, where GetParam() = 0.501

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="Tau/TauExtremes.PoiseuilleStaysExact/0.51" classname="Tau/TauExtremes.PoiseuilleStaysExact/0.51" time="1.74196" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Tau/TauExtremes.PoiseuilleStaysExact/1
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Tau/TauExtremes
[ RUN      ] Tau/TauExtremes.PoiseuilleStaysExact/1
tau 0.510: max deviation from the parabola 3.49e-05 of the peak
/work/main/tests/stability/test_fluid_extremes.cpp:49: Failure
Expected: (err) &lt; (1e-9), actual: 3.48807e-05 vs 1e-09
[  FAILED  ] Tau/TauExtremes.PoiseuilleStaysExact/1, where GetParam() = 0.51 (1730 ms)
[----------] 1 test from Tau/TauExtremes (1730 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1730 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] Tau/TauExtremes.PoiseuilleStaysExact/1, where GetParam() = 0.51

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="Tau/TauExtremes.PoiseuilleStaysExact/5" classname="Tau/TauExtremes.PoiseuilleStaysExact/5" time="0.598369" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Tau/TauExtremes.PoiseuilleStaysExact/2
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Tau/TauExtremes
[ RUN      ] Tau/TauExtremes.PoiseuilleStaysExact/2
tau 5.000: max deviation from the parabola 2.61e-08 of the peak
/work/main/tests/stability/test_fluid_extremes.cpp:49: Failure
Expected: (err) &lt; (1e-9), actual: 2.6051e-08 vs 1e-09
[  FAILED  ] Tau/TauExtremes.PoiseuilleStaysExact/2, where GetParam() = 5 (589 ms)
[----------] 1 test from Tau/TauExtremes (589 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (589 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] Tau/TauExtremes.PoiseuilleStaysExact/2, where GetParam() = 5

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="ParticleExtremes.TwoSpheresHalfACellApartCollideStably" classname="ParticleExtremes.TwoSpheresHalfACellApartCollideStably" time="4.24605" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = ParticleExtremes.TwoSpheresHalfACellApartCollideStably
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from ParticleExtremes
[ RUN      ] ParticleExtremes.TwoSpheresHalfACellApartCollideStably
closest gap 0.106 radii, largest speed 0.951 of the approach, final relative speed 1.22e-08 of it
[       OK ] ParticleExtremes.TwoSpheresHalfACellApartCollideStably (4230 ms)
[----------] 1 test from ParticleExtremes (4230 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (4230 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="ParticleExtremes.SphereHalfACellFromAWallApproachesStably" classname="ParticleExtremes.SphereHalfACellFromAWallApproachesStably" time="2.89804" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = ParticleExtremes.SphereHalfACellFromAWallApproachesStably
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from ParticleExtremes
[ RUN      ] ParticleExtremes.SphereHalfACellFromAWallApproachesStably
closest gap 0.118 radii, largest speed 0.9713 of the approach, final speed 3.05e-05 of it
[       OK ] ParticleExtremes.SphereHalfACellFromAWallApproachesStably (2889 ms)
[----------] 1 test from ParticleExtremes (2889 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2889 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DemExtremes.StepAtHalfTheRayleighLimitKeepsTheHertzImpact" classname="DemExtremes.StepAtHalfTheRayleighLimitKeepsTheHertzImpact" time="0.0139824" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DemExtremes.StepAtHalfTheRayleighLimitKeepsTheHertzImpact
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DemExtremes
[ RUN      ] DemExtremes.StepAtHalfTheRayleighLimitKeepsTheHertzImpact
dt = 3.52e-08 s (36.0 steps in contact): duration +0.01%, overlap +0.03%, restitution +0.02%
[       OK ] DemExtremes.StepAtHalfTheRayleighLimitKeepsTheHertzImpact (4 ms)
[----------] 1 test from DemExtremes (4 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (5 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DemExtremes.DlvoThroughZeroGapOntoAWallStaysFinite" classname="DemExtremes.DlvoThroughZeroGapOntoAWallStaysFinite" time="1.3313" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DemExtremes.DlvoThroughZeroGapOntoAWallStaysFinite
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DemExtremes
[ RUN      ] DemExtremes.DlvoThroughZeroGapOntoAWallStaysFinite
sphere-wall: load 2.559e-09 N, DLVO force at contact -2.443e-08 N, overlap 3.181e-08 m, Hertz balance 3.181e-08 m
[       OK ] DemExtremes.DlvoThroughZeroGapOntoAWallStaysFinite (1320 ms)
[----------] 1 test from DemExtremes (1320 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1320 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DemExtremes.DlvoThroughZeroGapBetweenTwoParticlesStaysFinite" classname="DemExtremes.DlvoThroughZeroGapBetweenTwoParticlesStaysFinite" time="1.23674" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DemExtremes.DlvoThroughZeroGapBetweenTwoParticlesStaysFinite
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DemExtremes
[ RUN      ] DemExtremes.DlvoThroughZeroGapBetweenTwoParticlesStaysFinite
sphere-sphere: load 4.306e-09 N, DLVO force at contact -8.797e-09 N, overlap 2.476e-08 m, Hertz balance 2.475e-08 m
[       OK ] DemExtremes.DlvoThroughZeroGapBetweenTwoParticlesStaysFinite (1225 ms)
[----------] 1 test from DemExtremes (1225 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1225 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="CoupledExtremes.FeedOfTwentyPercent" classname="CoupledExtremes.FeedOfTwentyPercent" time="6.55636" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = CoupledExtremes.FeedOfTwentyPercent
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from CoupledExtremes
[ RUN      ] CoupledExtremes.FeedOfTwentyPercent
step 1089/2880 ( 38%)  t = 0.0003781 s  48.92 MLUPS  ETA 3 s
step 1993/2880 ( 69%)  t = 0.000692 s  44.76 MLUPS  ETA 2 s
step 2744/2880 ( 95%)  t = 0.0009528 s  41.08 MLUPS  ETA 0 s
step 2880/2880 (100%)  t = 0.001 s  40.51 MLUPS  ETA 0 s
feed 20%: 13 placed, 0.75 owed, 13.75 due; 13 in the device; largest overlap 0 radii; fastest 0.0107 m/s
[       OK ] CoupledExtremes.FeedOfTwentyPercent (6512 ms)
[----------] 1 test from CoupledExtremes (6512 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (6513 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="CoupledExtremes.FeedOfFortyPercent" classname="CoupledExtremes.FeedOfFortyPercent" time="8.24823" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = CoupledExtremes.FeedOfFortyPercent
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from CoupledExtremes
[ RUN      ] CoupledExtremes.FeedOfFortyPercent
step 986/2880 ( 34%)  t = 0.0003424 s  44.25 MLUPS  ETA 4 s
step 1730/2880 ( 60%)  t = 0.0006007 s  38.82 MLUPS  ETA 3 s
step 2339/2880 ( 81%)  t = 0.0008122 s  35.00 MLUPS  ETA 1 s
step 2864/2880 ( 99%)  t = 0.0009944 s  32.14 MLUPS  ETA 0 s
step 2880/2880 (100%)  t = 0.001 s  32.05 MLUPS  ETA 0 s
feed 40%: 27 placed, 0.50 owed, 27.50 due; 27 in the device; largest overlap 0 radii; fastest 0.0129 m/s
[       OK ] CoupledExtremes.FeedOfFortyPercent (8204 ms)
[----------] 1 test from CoupledExtremes (8204 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (8205 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="CoupledExtremes.RunawayStopsWithADiagnosisAndKeepsTheLastGoodCheckpoint" classname="CoupledExtremes.RunawayStopsWithADiagnosisAndKeepsTheLastGoodCheckpoint" time="2.16677" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = CoupledExtremes.RunawayStopsWithADiagnosisAndKeepsTheLastGoodCheckpoint
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from CoupledExtremes
[ RUN      ] CoupledExtremes.RunawayStopsWithADiagnosisAndKeepsTheLastGoodCheckpoint
step 806/806 (100%)  t = 0.0002799 s  45.90 MLUPS  ETA 0 s
the run went unstable: particle 0 at (2.222e-05, 5.032e-05, 1.526e-05) m moves at 1.218 m/s (Mach 0.879), above run.max_mach = 0.500000 at step 116. Likely causes: a DEM step too close to the Rayleigh time, a particle density ratio below 0.5, or a load (gravity, a feed velocity) that drives particles faster than the lattice resolves; run `cloglb check`. The last good checkpoint is /tmp/cloglb-extremes-runaway/checkpoint.h5 (step 58). The data files hold the run up to the last good step.
[       OK ] CoupledExtremes.RunawayStopsWithADiagnosisAndKeepsTheLastGoodCheckpoint (2113 ms)
[---------...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="SphereArrayDrag.ZickHomsyAtSixteenCellsPerDiameter" classname="SphereArrayDrag.ZickHomsyAtSixteenCellsPerDiameter" time="23.3273" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SphereArrayDrag.ZickHomsyAtSixteenCellsPerDiameter
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SphereArrayDrag
[ RUN      ] SphereArrayDrag.ZickHomsyAtSixteenCellsPerDiameter
c = 0.027, L = 43: K = 2.0063 (Zick &amp; Homsy 2.008, -0.08%), drag / body force = 0.99988
c = 0.125, L = 26: K = 4.2872 (Zick &amp; Homsy 4.292, -0.11%), drag / body force = 0.99997
c = 0.343, L = 18: K = 15.4064 (Zick &amp; Homsy 15.400, +0.04%), drag / body force = 1.00003
c = 0.450, L = 17: K = 28.0006 (Zick &amp; Homsy 28.100, -0.35%), drag / body force = 1.00026
[       OK ] SphereArrayDrag.ZickHomsyAtSixteenCellsPerDiameter (23313 ms)
[----------] 1 test from SphereArrayDrag (23314 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (23314 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="SphereArrayDrag.ZickHomsyAtEightCellsPerDiameter" classname="SphereArrayDrag.ZickHomsyAtEightCellsPerDiameter" time="1.24372" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SphereArrayDrag.ZickHomsyAtEightCellsPerDiameter
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SphereArrayDrag
[ RUN      ] SphereArrayDrag.ZickHomsyAtEightCellsPerDiameter
c = 0.027, L = 21: K = 2.0124 (Zick &amp; Homsy 2.008, +0.22%), drag / body force = 0.99950
c = 0.125, L = 13: K = 4.2991 (Zick &amp; Homsy 4.292, +0.17%), drag / body force = 0.99975
c = 0.343, L = 9: K = 15.0069 (Zick &amp; Homsy 15.400, -2.55%), drag / body force = 0.99990
[       OK ] SphereArrayDrag.ZickHomsyAtEightCellsPerDiameter (1231 ms)
[----------] 1 test from SphereArrayDrag (1231 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1231 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="RotatingSphere.TorqueMatchesRotletWithPeriodicCorrection" classname="RotatingSphere.TorqueMatchesRotletWithPeriodicCorrection" time="13.7118" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = RotatingSphere.TorqueMatchesRotletWithPeriodicCorrection
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from RotatingSphere
[ RUN      ] RotatingSphere.TorqueMatchesRotletWithPeriodicCorrection
a = 8 cells, L = 48: T / T_ref = 0.9855
a = 8 cells, L = 32: T / T_ref = 0.9847
a = 4 cells, L = 24: T / T_ref = 0.9643
[       OK ] RotatingSphere.TorqueMatchesRotletWithPeriodicCorrection (13696 ms)
[----------] 1 test from RotatingSphere (13697 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (13697 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="ShearRotation.NeutrallyBuoyantSphereRotatesAtHalfTheShearRate" classname="ShearRotation.NeutrallyBuoyantSphereRotatesAtHalfTheShearRate" time="2.57965" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = ShearRotation.NeutrallyBuoyantSphereRotatesAtHalfTheShearRate
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from ShearRotation
[ RUN      ] ShearRotation.NeutrallyBuoyantSphereRotatesAtHalfTheShearRate
12 cells/D: Omega / (gamma/2) = 0.9871, drift 9.39e-05 cells
[       OK ] ShearRotation.NeutrallyBuoyantSphereRotatesAtHalfTheShearRate (2567 ms)
[----------] 1 test from ShearRotation (2568 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2568 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="ShearRotation.FreeSphereStableForTenToTheFiveSteps" classname="ShearRotation.FreeSphereStableForTenToTheFiveSteps" time="50.7196" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = ShearRotation.FreeSphereStableForTenToTheFiveSteps
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from ShearRotation
[ RUN      ] ShearRotation.FreeSphereStableForTenToTheFiveSteps
rho_p/rho_f = 1.0: Omega / (gamma/2) = 0.9792, z drift 4.21e-02 cells, max speed 5.72e-03 U
rho_p/rho_f = 0.5: Omega / (gamma/2) = 0.9792, z drift 4.21e-02 cells, max speed 5.72e-03 U
rho_p/rho_f = 10.0: Omega / (gamma/2) = 0.9791, z drift 4.22e-02 cells, max speed 5.72e-03 U
[       OK ] ShearRotation.FreeSphereStableForTenToTheFiveSteps (50706 ms)
[----------] 1 test from ShearRotation (50707 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (50707 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="LubricationApproach.SphereWallWithinTenPercentOfBrenner" classname="LubricationApproach.SphereWallWithinTenPercentOfBrenner" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="LubricationApproach.TwoEqualSpheresWithinTenPercentOfBrenner" classname="LubricationApproach.TwoEqualSpheresWithinTenPercentOfBrenner" time="48.2373" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = LubricationApproach.TwoEqualSpheresWithinTenPercentOfBrenner
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from LubricationApproach
[ RUN      ] LubricationApproach.TwoEqualSpheresWithinTenPercentOfBrenner
sphere-sphere, reference in the box: Brenner with the first reflection of the periodic images (at 4a: 1.4274, measured 1.4310)
  h/a      Brenner   IBM only   error    with lubrication  error
  2.000       1.659     1.663     +0.2%     1.663             +0.2%
  1.000       2.085     2.094     +0.4%     2.094             +0.4%
  0.500       2.811     2.843     +1.1%     2.843             +1.1%
  0.250       4.071     4.030     -1.0%     4.065             -0.1%
  0.100       7.446     6.289    -15.5%     7.702             +3.4%
  0.050      12.743     7.839    -38.5%    13.236             +3.9%
  0.020      28.143     9.149    -67.5%    28.809             +2.4%
  0.01...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="LubricationApproach.SweepsSphereWall" classname="LubricationApproach.SweepsSphereWall" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="LubricationApproach.SweepsTwoEqualSpheres" classname="LubricationApproach.SweepsTwoEqualSpheres" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="LubricationApproach.UnequalSpheresFollowTheLaw" classname="LubricationApproach.UnequalSpheresFollowTheLaw" time="11.7817" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = LubricationApproach.UnequalSpheresFollowTheLaw
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from LubricationApproach
[ RUN      ] LubricationApproach.UnequalSpheresFollowTheLaw
unequal spheres a2 = 2 a1: force increase from h = a1/4
  h/a1    law      IBM+lub  error
  0.100     0.0184    0.0192    +4.3%
  0.050     0.0475    0.0494    +4.0%
  0.020     0.1329    0.1356    +2.0%
  0.010     0.2738    0.2766    +1.0%
[       OK ] LubricationApproach.UnequalSpheresFollowTheLaw (11769 ms)
[----------] 1 test from LubricationApproach (11769 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (11769 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="CouplingInvariance.ForceIndependentOfSubStepsAndThreads" classname="CouplingInvariance.ForceIndependentOfSubStepsAndThreads" time="3.31366" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = CouplingInvariance.ForceIndependentOfSubStepsAndThreads
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from CouplingInvariance
[ RUN      ] CouplingInvariance.ForceIndependentOfSubStepsAndThreads
sub-steps 10: |dF|/|F| = 1.21e-07
/work/main/tests/coupling/test_coupling_invariance.cpp:46: Failure
Expected: ((fn - f1).norm()) &lt; (1e-8 * f1.norm()), actual: 1.83171e-18 vs 1.51424e-19
10 sub-steps
sub-steps 50: |dF|/|F| = 2.64e-07
/work/main/tests/coupling/test_coupling_invariance.cpp:46: Failure
Expected: ((fn - f1).norm()) &lt; (1e-8 * f1.norm()), actual: 4.00177e-18 vs 1.51424e-19
50 sub-steps
threads 1 vs 2: |dF|/|F| = 0.00e+00
[  FAILED  ] CouplingInvariance.ForceIndependentOfSubStepsAndThreads (3300 ms)
[----------] 1 test from CouplingInvariance (3300 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (3301 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] CouplingInvariance.ForceIndependentOfSubStepsAndThreads

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="GalileanInvariance.DragOfAMovingArrayOverWholeCellCrossings" classname="GalileanInvariance.DragOfAMovingArrayOverWholeCellCrossings" time="3.96417" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = GalileanInvariance.DragOfAMovingArrayOverWholeCellCrossings
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from GalileanInvariance
[ RUN      ] GalileanInvariance.DragOfAMovingArrayOverWholeCellCrossings
at rest: c = 0.0654, U = 2.2858e-04, K = 2.8519 (Zick &amp; Homsy 2.810 at 0.064), drag / G L^3 = 1.000001
against the flow, W = (-0.020, 0.000, 0.000): U - W = 2.2863e-04, K = 2.8513 (-0.020% against rest), drag / G L^3 = 1.000000, ranging -0.11% to +0.07% over a crossing
across the flow, W = (0.000, 0.020, 0.000): U - W = 2.2862e-04, K = 2.8515 (-0.015% against rest), drag / G L^3 = 0.999999, ranging -0.18% to +0.16% over a crossing
along a diagonal, W = (0.020, -0.010, 0.005): U - W = 2.2866e-04, K = 2.8509 (-0.036% against rest), drag / G L^3 = 1.000000, ranging -0.20% to +0.16% over a crossing
[       OK ] GalileanInvariance.DragOfAMovingArrayOverWholeCellCrossings (3...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="MomentumConservation.ClosedPeriodicBoxWithCollidingLubricatedDlvoParticles" classname="MomentumConservation.ClosedPeriodicBoxWithCollidingLubricatedDlvoParticles" time="0.603537" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MomentumConservation.ClosedPeriodicBoxWithCollidingLubricatedDlvoParticles
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MomentumConservation
[ RUN      ] MomentumConservation.ClosedPeriodicBoxWithCollidingLubricatedDlvoParticles
gaps after 300 fluid steps: head-on -30.73 nm, oblique -7.17 nm
largest change of the total momentum 2.115e-22 N s = 2.03e-10 of the loads' impulse 1.042e-12 N s on one particle; the drag's reactions handed over 2.479e-14 N s in all
[       OK ] MomentumConservation.ClosedPeriodicBoxWithCollidingLubricatedDlvoParticles (593 ms)
[----------] 1 test from MomentumConservation (594 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (594 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="SubstepConvergence.ContactDlvoAndLubricationInsideTheFluidStep" classname="SubstepConvergence.ContactDlvoAndLubricationInsideTheFluidStep" time="4.30308" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SubstepConvergence.ContactDlvoAndLubricationInsideTheFluidStep
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SubstepConvergence
[ RUN      ] SubstepConvergence.ContactDlvoAndLubricationInsideTheFluidStep
384 sub-steps: gap -17.854 nm after 300 fluid steps (104.1 us); every 30 steps: 19.453 7.891 3.262 1.443 0.018 -3.444 -6.763 -9.890 -12.800 -15.481 nm
   6 -&gt;   12 sub-steps: largest gap difference 5.606e-03 nm
  12 -&gt;   24 sub-steps: largest gap difference 3.882e-03 nm, order 0.53
  24 -&gt;   48 sub-steps: largest gap difference 2.339e-03 nm, order 0.73
  48 -&gt;   96 sub-steps: largest gap difference 1.289e-03 nm, order 0.86
  96 -&gt;  192 sub-steps: largest gap difference 6.772e-04 nm, order 0.93
 192 -&gt;  384 sub-steps: largest gap difference 3.472e-04 nm, order 0.96
error at 12 sub-steps (the fouling cases'): 7.763e-03 nm, 0.039% of the 20 nm approach
[       OK ] ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="TenCate.PeakSettlingVelocityWithinFivePercent" classname="TenCate.PeakSettlingVelocityWithinFivePercent" time="29.7997" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = TenCate.PeakSettlingVelocityWithinFivePercent
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from TenCate
[ RUN      ] TenCate.PeakSettlingVelocityWithinFivePercent
E1: u_max = 0.03473 m/s (ten Cate 0.03599, -3.5%), tau 1.355, 1368 steps
E2: u_max = 0.05729 m/s (ten Cate 0.05718, +0.2%), tau 0.807, 1328 steps
E3: u_max = 0.08662 m/s (ten Cate 0.08727, -0.7%), tau 0.608, 1386 steps
E4: u_max = 0.11905 m/s (ten Cate 0.12224, -2.6%), tau 0.540, 1484 steps
[       OK ] TenCate.PeakSettlingVelocityWithinFivePercent (29787 ms)
[----------] 1 test from TenCate (29788 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (29788 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="WetCollision.NoReboundBelowTheCriticalStokesNumberInOil" classname="WetCollision.NoReboundBelowTheCriticalStokesNumberInOil" time="6.36902" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = WetCollision.NoReboundBelowTheCriticalStokesNumberInOil
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from WetCollision
[ RUN      ] WetCollision.NoReboundBelowTheCriticalStokesNumberInOil
steel in oil, St = 1.9: e_eff / e_dry = 0.000
[       OK ] WetCollision.NoReboundBelowTheCriticalStokesNumberInOil (6357 ms)
[----------] 1 test from WetCollision (6357 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (6358 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="WetCollision.GlassInWaterFollowsTheMeasuredFit" classname="WetCollision.GlassInWaterFollowsTheMeasuredFit" time="0.773176" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = WetCollision.GlassInWaterFollowsTheMeasuredFit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from WetCollision
[ RUN      ] WetCollision.GlassInWaterFollowsTheMeasuredFit
glass in water, St = 29.0: e_eff / e_dry = 0.323 (fit 0.299)
[       OK ] WetCollision.GlassInWaterFollowsTheMeasuredFit (761 ms)
[----------] 1 test from WetCollision (761 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (761 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="WetCollision.SteelInAirFollowsTheMeasuredFit" classname="WetCollision.SteelInAirFollowsTheMeasuredFit" time="0.541693" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = WetCollision.SteelInAirFollowsTheMeasuredFit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from WetCollision
[ RUN      ] WetCollision.SteelInAirFollowsTheMeasuredFit
steel in air, St = 497.1: e_eff / e_dry = 0.926 (fit 0.932)
[       OK ] WetCollision.SteelInAirFollowsTheMeasuredFit (530 ms)
[----------] 1 test from WetCollision (530 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (530 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="UnresolvedCoupling.MomentumIsConservedToRoundOff" classname="UnresolvedCoupling.MomentumIsConservedToRoundOff" time="0.0979006" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = UnresolvedCoupling.MomentumIsConservedToRoundOff
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from UnresolvedCoupling
[ RUN      ] UnresolvedCoupling.MomentumIsConservedToRoundOff
particle momentum left 1.189e-21 of 1.822e-16; drift 2.03e-10 -6.15e-11 8.92e-11
[       OK ] UnresolvedCoupling.MomentumIsConservedToRoundOff (86 ms)
[----------] 1 test from UnresolvedCoupling (86 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (86 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="UnresolvedCoupling.SingleSphereReachesStokesVelocity" classname="UnresolvedCoupling.SingleSphereReachesStokesVelocity" time="2.65248" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = UnresolvedCoupling.SingleSphereReachesStokesVelocity
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from UnresolvedCoupling
[ RUN      ] UnresolvedCoupling.SingleSphereReachesStokesVelocity
settling velocity 2.2031e-06 m/s, Stokes 2.1800e-06 m/s (+1.06%), eps at the particle 0.99999655
[       OK ] UnresolvedCoupling.SingleSphereReachesStokesVelocity (2639 ms)
[----------] 1 test from UnresolvedCoupling (2639 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2639 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="KochHillArrays.OrderedAgainstZickHomsyRandomAgainstHillKochLadd" classname="KochHillArrays.OrderedAgainstZickHomsyRandomAgainstHillKochLadd" time="3.73539" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = KochHillArrays.OrderedAgainstZickHomsyRandomAgainstHillKochLadd
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from KochHillArrays
[ RUN      ] KochHillArrays.OrderedAgainstZickHomsyRandomAgainstHillKochLadd
ordered: phi 0.1250, K = 4.2991 (Zick &amp; Homsy 4.292, +0.17%)
random (64 spheres): phi 0.2000, F = 5.3180, Hill-Koch-Ladd 5.4479 (-2.4%), Re 9.6e-05, shift from the lattice 6.4 spacings
[       OK ] KochHillArrays.OrderedAgainstZickHomsyRandomAgainstHillKochLadd (3725 ms)
[----------] 1 test from KochHillArrays (3725 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (3726 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="GlideInShear.SecondaryMinimumParticleGlidesAlongTheFloor" classname="GlideInShear.SecondaryMinimumParticleGlidesAlongTheFloor" time="11.9807" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = GlideInShear.SecondaryMinimumParticleGlidesAlongTheFloor
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from GlideInShear
[ RUN      ] GlideInShear.SecondaryMinimumParticleGlidesAlongTheFloor
travelled 2.99e-06 m (1.20 radii) in 0.00043 s, speed 0.00691 m/s = 0.41 of the fluid at the centre; held in the secondary minimum at 660 of 660 updates
U / (gamma a) = 0.4147, the resistances' balance 0.4127: ratio 1.0048
[       OK ] GlideInShear.SecondaryMinimumParticleGlidesAlongTheFloor (11967 ms)
[----------] 1 test from GlideInShear (11968 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (11968 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="AdheredParticle.AtRestAtDemStepsUpToThreeTenthsOfTheRayleighTime" classname="AdheredParticle.AtRestAtDemStepsUpToThreeTenthsOfTheRayleighTime" time="7.85478" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = AdheredParticle.AtRestAtDemStepsUpToThreeTenthsOfTheRayleighTime
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from AdheredParticle
[ RUN      ] AdheredParticle.AtRestAtDemStepsUpToThreeTenthsOfTheRayleighTime
rms speed of the adhered particle, 12 sub-steps, lubrication on: 4.18e-10 m/s
rms speed of the adhered particle, 7 sub-steps, lubrication on: 4.22e-10 m/s
rms speed of the adhered particle, 5 sub-steps, lubrication on: 4.2e-10 m/s
rms speed of the adhered particle, 12 sub-steps, lubrication off: 1.05e-10 m/s
rms speed of the adhered particle, 7 sub-steps, lubrication off: 1.08e-10 m/s
rms speed of the adhered particle, 5 sub-steps, lubrication off: 1.1e-10 m/s
[       OK ] AdheredParticle.AtRestAtDemStepsUpToThreeTenthsOfTheRayleighTime (7843 ms)
[----------] 1 test from AdheredParticle (7843 ms total)

[----------] Global test environment tear-down
[==========]...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="PressedPair.StableAndAtRestForTenToTheFiveFluidStepsWithoutLubrication" classname="PressedPair.StableAndAtRestForTenToTheFiveFluidStepsWithoutLubrication" time="38.636" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = PressedPair.StableAndAtRestForTenToTheFiveFluidStepsWithoutLubrication
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from PressedPair
[ RUN      ] PressedPair.StableAndAtRestForTenToTheFiveFluidStepsWithoutLubrication
attraction 8.8e-09 N, overlap at balance 19 nm
pressed pair over fluid steps 50000-100000: rms speed 3.48e-14 m/s, largest gap -19 nm
[       OK ] PressedPair.StableAndAtRestForTenToTheFiveFluidStepsWithoutLubrication (38621 ms)
[----------] 1 test from PressedPair (38622 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (38622 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="StepForce.InertiaConvergesToParticlePlusAddedMass" classname="StepForce.InertiaConvergesToParticlePlusAddedMass" time="2.10499" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = StepForce.InertiaConvergesToParticlePlusAddedMass
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from StepForce
[ RUN      ] StepForce.InertiaConvergesToParticlePlusAddedMass
 6 cells/D: t nu/R^2 = 0.111 (2 steps): v / U = 0.1448, exact 0.1635, inertia ratio 1.129
 6 cells/D: t nu/R^2 = 0.222 (4 steps): v / U = 0.2691, exact 0.2546, inertia ratio 0.946
 6 cells/D: t nu/R^2 = 0.500 (9 steps): v / U = 0.4375, exact 0.3895, inertia ratio 0.890
 8 cells/D: t nu/R^2 = 0.125 (4 steps): v / U = 0.1917, exact 0.1772, inertia ratio 0.924
 8 cells/D: t nu/R^2 = 0.219 (7 steps): v / U = 0.2838, exact 0.2523, inertia ratio 0.889
 8 cells/D: t nu/R^2 = 0.500 (16 steps): v / U = 0.4105, exact 0.3895, inertia ratio 0.949
12 cells/D: t nu/R^2 = 0.111 (8 steps): v / U = 0.1870, exact 0.1635, inertia ratio 0.875
12 cells/D: t nu/R^2 = 0.208 (15 steps): v / U = 0.2673, exact 0.2451, iner...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="DrivenApproach.SolvedForcingOntoAWallAt8CellsPerDiameterReported" classname="DrivenApproach.SolvedForcingOntoAWallAt8CellsPerDiameterReported" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.SolvedForcingOntoAWallAt12CellsPerDiameter" classname="DrivenApproach.SolvedForcingOntoAWallAt12CellsPerDiameter" time="82.1857" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DrivenApproach.SolvedForcingOntoAWallAt12CellsPerDiameter
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DrivenApproach
[ RUN      ] DrivenApproach.SolvedForcingOntoAWallAt12CellsPerDiameter
sphere-wall, 12 cells/D, tau 2, solved forcing: Re = 0.01, St = 0.00222, DEM dt 28.9 ns, c dt / m* = 9.95 at the end gap (m* = 1.5 m)
  interval (h/a)      reference   resolved   error
  0.5000 -&gt; 0.2000      1.3061     1.3070    +0.1%
  0.2000 -&gt; 0.1000      0.8352     0.8324    -0.3%
  0.1000 -&gt; 0.0500      0.7701     0.7871    +2.2%
  0.0500 -&gt; 0.0200      0.9668     0.9785    +1.2%
  0.0200 -&gt; 0.0100      0.7116     0.7106    -0.1%
  0.0100 -&gt; 0.0050      0.7030     0.7007    -0.3%
  0.0050 -&gt; 0.0028      0.5845     0.5830    -0.3%
  0.0028 -&gt; 0.0014      0.6963     0.6952    -0.2%
[       OK ] DrivenApproach.SolvedForcingOntoAWallAt12CellsPerDiameter (82174 ms)
[---------...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="DrivenApproach.SolvedForcingOntoAWallAt16CellsPerDiameter" classname="DrivenApproach.SolvedForcingOntoAWallAt16CellsPerDiameter" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.SolvedForcingOntoAHeldSphereAt8CellsPerDiameterReported" classname="DrivenApproach.SolvedForcingOntoAHeldSphereAt8CellsPerDiameterReported" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.SolvedForcingOntoAHeldSphereAt12CellsPerDiameter" classname="DrivenApproach.SolvedForcingOntoAHeldSphereAt12CellsPerDiameter" time="42.4156" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DrivenApproach.SolvedForcingOntoAHeldSphereAt12CellsPerDiameter
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DrivenApproach
[ RUN      ] DrivenApproach.SolvedForcingOntoAHeldSphereAt12CellsPerDiameter
sphere onto a held sphere, 12 cells/D, tau 2, solved forcing: Re = 0.01, St = 0.00222, DEM dt 28.9 ns, c dt / m* = 2.51 at the end gap (m* = 1.5 m)
  interval (h/a)      reference   resolved   error
  0.5000 -&gt; 0.2000      0.5453     0.5370    -1.5%
  0.2000 -&gt; 0.1000      0.2943     0.2913    -1.0%
  0.1000 -&gt; 0.0500      0.2409     0.2441    +1.3%
  0.0500 -&gt; 0.0200      0.2747     0.2821    +2.7%
  0.0200 -&gt; 0.0100      0.1903     0.1937    +1.8%
  0.0100 -&gt; 0.0050      0.1826     0.1843    +0.9%
  0.0050 -&gt; 0.0028      0.1494     0.1501    +0.5%
  0.0028 -&gt; 0.0014      0.1763     0.1767    +0.2%
[       OK ] DrivenApproach.SolvedForcingOntoAHeldSphereAt12CellsP...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="DrivenApproach.SolvedForcingOntoAHeldSphereAt16CellsPerDiameter" classname="DrivenApproach.SolvedForcingOntoAHeldSphereAt16CellsPerDiameter" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.OntoAWallAt8CellsPerDiameterReported" classname="DrivenApproach.OntoAWallAt8CellsPerDiameterReported" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.OntoAWallAt12CellsPerDiameter" classname="DrivenApproach.OntoAWallAt12CellsPerDiameter" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.OntoAWallAt16CellsPerDiameter" classname="DrivenApproach.OntoAWallAt16CellsPerDiameter" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.OntoAHeldSphereAt12CellsPerDiameter" classname="DrivenApproach.OntoAHeldSphereAt12CellsPerDiameter" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.OntoAWallAt12CellsPerDiameterTau2" classname="DrivenApproach.OntoAWallAt12CellsPerDiameterTau2" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.OntoAHeldSphereAt12CellsPerDiameterTau2" classname="DrivenApproach.OntoAHeldSphereAt12CellsPerDiameterTau2" time="0" status="disabled">
		<system-out>Disabled</system-out>
	</testcase>
	<testcase name="DrivenApproach.DlvoCrossingOntoAWall" classname="DrivenApproach.DlvoCrossingOntoAWall" time="6.19717" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DrivenApproach.DlvoCrossingOntoAWall
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DrivenApproach
[ RUN      ] DrivenApproach.DlvoCrossingOntoAWall
sphere-wall, 8 cells/D, DLVO: from the secondary minimum (3.516 nm) to the barrier (0.906 nm) under 3.2 nN: 66.68 us, quasi-static 66.75 us (-0.1%)
sphere-wall, 12 cells/D, DLVO: from the secondary minimum (3.516 nm) to the barrier (0.906 nm) under 3.2 nN: 66.67 us, quasi-static 66.75 us (-0.1%)
sphere-wall, 16 cells/D, DLVO: from the secondary minimum (3.516 nm) to the barrier (0.906 nm) under 3.2 nN: 66.68 us, quasi-static 66.75 us (-0.1%)
[       OK ] DrivenApproach.DlvoCrossingOntoAWall (6185 ms)
[----------] 1 test from DrivenApproach (6185 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (6185 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DrivenApproach.DlvoCrossingOntoAHeldSphere" classname="DrivenApproach.DlvoCrossingOntoAHeldSphere" time="2.51611" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DrivenApproach.DlvoCrossingOntoAHeldSphere
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DrivenApproach
[ RUN      ] DrivenApproach.DlvoCrossingOntoAHeldSphere
sphere-sphere, 8 cells/D, DLVO: from the secondary minimum (4.369 nm) to the barrier (0.625 nm) under 5.38 nN: 14 us, quasi-static 13.99 us (+0.1%)
sphere-sphere, 12 cells/D, DLVO: from the secondary minimum (4.369 nm) to the barrier (0.625 nm) under 5.38 nN: 14.02 us, quasi-static 13.99 us (+0.2%)
sphere-sphere, 16 cells/D, DLVO: from the secondary minimum (4.369 nm) to the barrier (0.625 nm) under 5.38 nN: 14.04 us, quasi-static 13.99 us (+0.4%)
[       OK ] DrivenApproach.DlvoCrossingOntoAHeldSphere (2503 ms)
[----------] 1 test from DrivenApproach (2503 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2503 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="outputs.run_connected_demo" classname="outputs.run_connected_demo" time="4.90203" status="run">
		<system-out>case connected-flow (/work/main/cases/connected-flow.toml)
  grid                70 x 130 x 10 = 91000 cells
  dx                  2e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.7
  nu                  1e-06 m^2/s
  nu (lattice)        0.06667
  dt                  2.667e-07 s
  velocity            0.01013 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.00135 dx/dt
  lattice Mach        0.002338
  Reynolds            0.2025 (length 2e-05 m)
  density variation   0.1872 % (estimated)
  steps               3750 (0.001 s simulated)
  memory              21.1 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -     21.10 MB  (single populations, flags, moments)
running on 1 thread(s), output in /work/main/build/single/tests/io/out-paraview
  memory fluid                 185 B/cell                -     21.10 MB  (populations 152, flags 1, moments 32)
step 1675/3750 ( 45%)  t = 0.0004467 s  63.64 MLUPS  ETA 2 s
st...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="outputs.paraview_and_h5py" classname="outputs.paraview_and_h5py" time="2.32228" status="run">
		<system-out>PASS h5 units attributes: {'time_s': 's', 'pressure_drop_Pa': 'Pa'}
PASS pvd time steps: [0.0, 0.000250133333333, 0.000500266666667, 0.0007504, 0.001]
PASS cell arrays: ['velocity_m_s', 'pressure_Pa', 'flags']
PASS velocity has 3 components
PASS spacing is dx in metres: (2e-06, 2e-06, 2e-06)
PASS mean velocity equals the HDF5 diagnostics: -0.005373072849492256 vs -0.0053730728494922955
PASS outlet-plane flux from VTK equals U W D: 1.26000e-11 vs 1.26000e-11 m^3/s
PASS pressure drop from VTK equals the HDF5 diagnostics: 104.498 vs 104.498 Pa
PASS pressure falls along the flow
PASS geometry polydata: 6 faces per pillar: 90 faces
PASS geometry inside the domain: (1.9999999999999998e-05, 0.00011999999999999999, 3.9999999999999996e-05, 0.00021999999999999998, 0.0, 1.9999999999999998e-05)
PASS particles polydata (empty until particles exist)
12 passed, 0 failed
</system-out>
	</testcase>
	<testcase name="ForceField.DrivesLikeTheBodyForce" classname="ForceField.DrivesLikeTheBodyForce" time="0.0794003" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = ForceField.DrivesLikeTheBodyForce
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from ForceField
[ RUN      ] ForceField.DrivesLikeTheBodyForce
/work/main/tests/lbm/test_poiseuille.cpp:62: Failure
Expected: (poiseuille_error(model, 0.8, 1.0 / 0.8, true)) &lt; (1e-9), actual: 9.25266e-07 vs 1e-09
trt
/work/main/tests/lbm/test_poiseuille.cpp:62: Failure
Expected: (poiseuille_error(model, 0.8, 1.0 / 0.8, true)) &lt; (1e-9), actual: 9.15528e-07 vs 1e-09
mrt
[  FAILED  ] ForceField.DrivesLikeTheBodyForce (68 ms)
[----------] 1 test from ForceField (68 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (69 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] ForceField.DrivesLikeTheBodyForce

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="BgkPoiseuille.ErrorGrowsAwayFromTheExactTau" classname="BgkPoiseuille.ErrorGrowsAwayFromTheExactTau" time="0.0540767" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = BgkPoiseuille.ErrorGrowsAwayFromTheExactTau
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from BgkPoiseuille
[ RUN      ] BgkPoiseuille.ErrorGrowsAwayFromTheExactTau
/work/main/tests/lbm/test_poiseuille.cpp:69: Failure
Expected: (err_exact) &lt; (1e-9), actual: 7.81747e-07 vs 1e-09
[  FAILED  ] BgkPoiseuille.ErrorGrowsAwayFromTheExactTau (44 ms)
[----------] 1 test from BgkPoiseuille (44 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (45 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] BgkPoiseuille.ErrorGrowsAwayFromTheExactTau

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="MrtPoiseuille.ExactWhenBulkRateEqualsShearRate" classname="MrtPoiseuille.ExactWhenBulkRateEqualsShearRate" time="0.136303" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MrtPoiseuille.ExactWhenBulkRateEqualsShearRate
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MrtPoiseuille
[ RUN      ] MrtPoiseuille.ExactWhenBulkRateEqualsShearRate
/work/main/tests/lbm/test_poiseuille.cpp:79: Failure
Expected: (poiseuille_error(CollisionModel::mrt, tau, 1.0 / tau)) &lt; (1e-9), actual: 2.62304e-06 vs 1e-09
tau = 0.59999999999999998
/work/main/tests/lbm/test_poiseuille.cpp:79: Failure
Expected: (poiseuille_error(CollisionModel::mrt, tau, 1.0 / tau)) &lt; (1e-9), actual: 2.35384e-07 vs 1e-09
tau = 1
/work/main/tests/lbm/test_poiseuille.cpp:79: Failure
Expected: (poiseuille_error(CollisionModel::mrt, tau, 1.0 / tau)) &lt; (1e-9), actual: 1.21881e-08 vs 1e-09
tau = 3
[  FAILED  ] MrtPoiseuille.ExactWhenBulkRateEqualsShearRate (125 ms)
[----------] 1 test from MrtPoiseuille (126 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (126 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] MrtPoiseuille.ExactWhenBulkRateEqualsShearRate

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="MrtPoiseuille.DefaultRatesAreSecondOrderClose" classname="MrtPoiseuille.DefaultRatesAreSecondOrderClose" time="0.132473" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MrtPoiseuille.DefaultRatesAreSecondOrderClose
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MrtPoiseuille
[ RUN      ] MrtPoiseuille.DefaultRatesAreSecondOrderClose
[       OK ] MrtPoiseuille.DefaultRatesAreSecondOrderClose (123 ms)
[----------] 1 test from MrtPoiseuille (123 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (123 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="MovingWall.CouetteProfileIsLinearAndExact" classname="MovingWall.CouetteProfileIsLinearAndExact" time="0.142222" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MovingWall.CouetteProfileIsLinearAndExact
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MovingWall
[ RUN      ] MovingWall.CouetteProfileIsLinearAndExact
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 4.5919305601861693e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.0012499954080694398,
U * (k + 0.5) / kHeight evaluates to 0.00125, and
1e-10 * U evaluates to 2e-12.
tau 0.59999999999999998
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 3.7280756472495892e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 3.7280756472495892e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 1.3697570658884745e-08, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.003749986302429341,
U * (k + 0.5) / kHeight evaluates to 0.0037499999999999999, and
1e-10 * U evaluates to 2e-12.
tau 0.59999999999999998
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 3.660716195519709e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -3.660716195519709e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 2.1524680118151229e-08, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.0062499784753198822,
U * (k + 0.5) / kHeight evaluates to 0.0062500000000000003, and
1e-10 * U evaluates to 2e-12.
tau 0.59999999999999998
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 3.4629010966351329e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 3.4629010966351329e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 2.5525860253630683e-08, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.0087499744741397472,
U * (k + 0.5) / kHeight evaluates to 0.0087500000000000008, and
1e-10 * U evaluates to 2e-12.
tau 0.59999999999999998
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 3.5743141976805783e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -3.5743141976805783e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 2.6906436269985567e-08, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.01124997309356373,
U * (k + 0.5) / kHeight evaluates to 0.01125, and
1e-10 * U evaluates to 2e-12.
tau 0.59999999999999998
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 5.2341420377060868e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 5.2341420377060868e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 2.5726252066149424e-08, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.013749974273747934,
U * (k + 0.5) / kHeight evaluates to 0.01375, and
1e-10 * U evaluates to 2e-12.
tau 0.59999999999999998
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.8962964636834204e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -1.8962964636834204e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 1.8432241514348968e-08, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.016249981567758486,
U * (k + 0.5) / kHeight evaluates to 0.016250000000000001, and
1e-10 * U evaluates to 2e-12.
tau 0.59999999999999998
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 5.3387339295551989e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 5.3387339295551989e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 7.0602368847094699e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.018749992939763115,
U * (k + 0.5) / kHeight evaluates to 0.018749999999999999, and
1e-10 * U evaluates to 2e-12.
tau 0.59999999999999998
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 5.6388671843583036e-11, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -5.6388671843583036e-11,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 1.0680006753104043e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.0012499989319993247,
U * (k + 0.5) / kHeight evaluates to 0.00125, and
1e-10 * U evaluates to 2e-12.
tau 1
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 3.4835068174548124e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -3.4835068174548124e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 3.204111431037715e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.0037499967958885688,
U * (k + 0.5) / kHeight evaluates to 0.0037499999999999999, and
1e-10 * U evaluates to 2e-12.
tau 1
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 3.5166181088492568e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 3.5166181088492568e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 5.0859043226880729e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.0062499949140956777,
U * (k + 0.5) / kHeight evaluates to 0.0062500000000000003, and
1e-10 * U evaluates to 2e-12.
tau 1
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 2.7762325778038363e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -2.7762325778038363e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 6.189395098873951e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.008749993810604902,
U * (k + 0.5) / kHeight evaluates to 0.0087500000000000008, and
1e-10 * U evaluates to 2e-12.
tau 1
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 4.7339199235784218e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 4.7339199235784218e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 6.884234840173753e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.011249993115765159,
U * (k + 0.5) / kHeight evaluates to 0.01125, and
1e-10 * U evaluates to 2e-12.
tau 1
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.5552359404320045e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -1.5552359404320045e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 6.9971906723614863e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.013749993002809328,
U * (k + 0.5) / kHeight evaluates to 0.01375, and
1e-10 * U evaluates to 2e-12.
tau 1
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 4.4565240399924729e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 4.4565240399924729e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 5.4758538745036667e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.016249994524146126,
U * (k + 0.5) / kHeight evaluates to 0.016250000000000001, and
1e-10 * U evaluates to 2e-12.
tau 1
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.0186340665897197e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -1.0186340665897197e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 2.1558435071844517e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.018749997844156492,
U * (k + 0.5) / kHeight evaluates to 0.018749999999999999, and
1e-10 * U evaluates to 2e-12.
tau 1
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 2.2919266496267579e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 2.2919266496267579e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 1.7504028456717668e-10, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.0012499998249597155,
U * (k + 0.5) / kHeight evaluates to 0.00125, and
1e-10 * U evaluates to 2e-12.
tau 2
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.7081447346061973e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 1.7081447346061973e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 4.4406554908921203e-10, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.0037499995559344508,
U * (k + 0.5) / kHeight evaluates to 0.0037499999999999999, and
1e-10 * U evaluates to 2e-12.
tau 2
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.0203393675380769e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -1.0203393675380769e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 7.2883352738445373e-10, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.006249999271166473,
U * (k + 0.5) / kHeight evaluates to 0.0062500000000000003, and
1e-10 * U evaluates to 2e-12.
tau 2
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.1345946391803562e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 1.1345946391803562e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 9.6150074707646027e-10, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.0087499990384992538,
U * (k + 0.5) / kHeight evaluates to 0.0087500000000000008, and
1e-10 * U evaluates to 2e-12.
tau 2
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.4460965742946189e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -1.4460965742946189e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 1.1948736756972611e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.011249998805126324,
U * (k + 0.5) / kHeight evaluates to 0.01125, and
1e-10 * U evaluates to 2e-12.
tau 2
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.4370016272564169e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 1.4370016272564169e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 1.1386259782253383e-09, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.013749998861374022,
U * (k + 0.5) / kHeight evaluates to 0.01375, and
1e-10 * U evaluates to 2e-12.
tau 2
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.5461409911718465e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -1.5461409911718465e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 6.7476776596797627e-10, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.016249999325232235,
U * (k + 0.5) / kHeight evaluates to 0.016250000000000001, and
1e-10 * U evaluates to 2e-12.
tau 2
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 6.5483618444985699e-11, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to 6.5483618444985699e-11,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
/work/main/tests/lbm/test_poiseuille.cpp:107: Failure
The difference between fluid.velocity()[at] and U * (k + 0.5) / kHeight is 3.2573552882775303e-10, which exceeds 1e-10 * U, where
fluid.velocity()[at] evaluates to 0.01874999967426447,
U * (k + 0.5) / kHeight evaluates to 0.018749999999999999, and
1e-10 * U evaluates to 2e-12.
tau 2
/work/main/tests/lbm/test_poiseuille.cpp:108: Failure
The difference between fluid.velocity()[2 * fluid.grid().ncell + at] and 0.0 is 1.7462298252567932e-10, which exceeds 1e-12, where
fluid.velocity()[2 * fluid.grid().ncell + at] evaluates to -1.7462298252567932e-10,
0.0 evaluates to 0, and
1e-12 evaluates to 9.9999999999999998e-13.
[  FAILED  ] MovingWall.CouetteProfileIsLinearAndExact (130 ms)
[----------] 1 test from MovingWall (130 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (131 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] MovingWall.CouetteProfileIsLinearAndExact

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="MovingWall.RefusesNormalOrNonWallVelocities" classname="MovingWall.RefusesNormalOrNonWallVelocities" time="0.00860758" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MovingWall.RefusesNormalOrNonWallVelocities
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MovingWall
[ RUN      ] MovingWall.RefusesNormalOrNonWallVelocities
[       OK ] MovingWall.RefusesNormalOrNonWallVelocities (0 ms)
[----------] 1 test from MovingWall (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Tau/TrtPoiseuille.MatchesParabolaToRoundoff/0.6" classname="Tau/TrtPoiseuille.MatchesParabolaToRoundoff/0.6" time="0.0915988" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Tau/TrtPoiseuille.MatchesParabolaToRoundoff/0
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Tau/TrtPoiseuille
[ RUN      ] Tau/TrtPoiseuille.MatchesParabolaToRoundoff/0
/work/main/tests/lbm/test_poiseuille.cpp:55: Failure
Expected: (err) &lt; (1e-9), actual: 3.29263e-06 vs 1e-09
tau = 0.59999999999999998
[  FAILED  ] Tau/TrtPoiseuille.MatchesParabolaToRoundoff/0, where GetParam() = 0.6 (82 ms)
[----------] 1 test from Tau/TrtPoiseuille (82 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (83 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] Tau/TrtPoiseuille.MatchesParabolaToRoundoff/0, where GetParam() = 0.6

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="Tau/TrtPoiseuille.MatchesParabolaToRoundoff/1" classname="Tau/TrtPoiseuille.MatchesParabolaToRoundoff/1" time="0.041171" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Tau/TrtPoiseuille.MatchesParabolaToRoundoff/1
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Tau/TrtPoiseuille
[ RUN      ] Tau/TrtPoiseuille.MatchesParabolaToRoundoff/1
/work/main/tests/lbm/test_poiseuille.cpp:55: Failure
Expected: (err) &lt; (1e-9), actual: 4.38788e-07 vs 1e-09
tau = 1
[  FAILED  ] Tau/TrtPoiseuille.MatchesParabolaToRoundoff/1, where GetParam() = 1 (29 ms)
[----------] 1 test from Tau/TrtPoiseuille (29 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (29 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] Tau/TrtPoiseuille.MatchesParabolaToRoundoff/1, where GetParam() = 1

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="Tau/TrtPoiseuille.MatchesParabolaToRoundoff/3" classname="Tau/TrtPoiseuille.MatchesParabolaToRoundoff/3" time="0.0211985" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Tau/TrtPoiseuille.MatchesParabolaToRoundoff/2
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Tau/TrtPoiseuille
[ RUN      ] Tau/TrtPoiseuille.MatchesParabolaToRoundoff/2
/work/main/tests/lbm/test_poiseuille.cpp:55: Failure
Expected: (err) &lt; (1e-9), actual: 4.50378e-08 vs 1e-09
tau = 3
[  FAILED  ] Tau/TrtPoiseuille.MatchesParabolaToRoundoff/2, where GetParam() = 3 (11 ms)
[----------] 1 test from Tau/TrtPoiseuille (11 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (12 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] Tau/TrtPoiseuille.MatchesParabolaToRoundoff/2, where GetParam() = 3

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="SquareDuct.SeriesSolutionReference" classname="SquareDuct.SeriesSolutionReference" time="0.00812231" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SquareDuct.SeriesSolutionReference
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SquareDuct
[ RUN      ] SquareDuct.SeriesSolutionReference
[       OK ] SquareDuct.SeriesSolutionReference (0 ms)
[----------] 1 test from SquareDuct (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="SquareDuct.SecondOrderConvergence" classname="SquareDuct.SecondOrderConvergence" time="358.469" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SquareDuct.SecondOrderConvergence
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SquareDuct
[ RUN      ] SquareDuct.SecondOrderConvergence
duct L2 errors: n=8 4.009e-03  n=16 8.765e-04  n=32 2.117e-04; orders 2.193 2.050, fit 2.122
[       OK ] SquareDuct.SecondOrderConvergence (358453 ms)
[----------] 1 test from SquareDuct (358453 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (358453 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="TaylorGreen.DecayRateTrt" classname="TaylorGreen.DecayRateTrt" time="0.160736" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = TaylorGreen.DecayRateTrt
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from TaylorGreen
[ RUN      ] TaylorGreen.DecayRateTrt
trt: decay rate 1.927594e-03, expected 1.927657e-03, error -3.297e-05
[       OK ] TaylorGreen.DecayRateTrt (149 ms)
[----------] 1 test from TaylorGreen (149 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (150 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="TaylorGreen.DecayRateBgk" classname="TaylorGreen.DecayRateBgk" time="0.149514" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = TaylorGreen.DecayRateBgk
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from TaylorGreen
[ RUN      ] TaylorGreen.DecayRateBgk
bgk: decay rate 1.928198e-03, expected 1.927657e-03, error 2.806e-04
[       OK ] TaylorGreen.DecayRateBgk (138 ms)
[----------] 1 test from TaylorGreen (139 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (139 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="TaylorGreen.DecayRateMrt" classname="TaylorGreen.DecayRateMrt" time="0.775099" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = TaylorGreen.DecayRateMrt
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from TaylorGreen
[ RUN      ] TaylorGreen.DecayRateMrt
mrt: decay rate 1.927594e-03, expected 1.927657e-03, error -3.297e-05
[       OK ] TaylorGreen.DecayRateMrt (763 ms)
[----------] 1 test from TaylorGreen (763 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (763 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="MassConservation.ClosedBoxTrt" classname="MassConservation.ClosedBoxTrt" time="0.544482" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MassConservation.ClosedBoxTrt
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MassConservation
[ RUN      ] MassConservation.ClosedBoxTrt
[       OK ] MassConservation.ClosedBoxTrt (533 ms)
[----------] 1 test from MassConservation (533 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (533 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="MassConservation.ClosedBoxMrt" classname="MassConservation.ClosedBoxMrt" time="5.75113" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MassConservation.ClosedBoxMrt
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MassConservation
[ RUN      ] MassConservation.ClosedBoxMrt
/work/main/tests/lbm/test_mass_conservation.cpp:34: Failure
Expected: (relative_mass_drift(lbm::CollisionModel::mrt)) &lt; (1e-12), actual: 3.00537e-12 vs 1e-12
[  FAILED  ] MassConservation.ClosedBoxMrt (5741 ms)
[----------] 1 test from MassConservation (5741 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (5742 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] MassConservation.ClosedBoxMrt

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="InletOutlet.ParabolicProfileDeliversFlux" classname="InletOutlet.ParabolicProfileDeliversFlux" time="166.146" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = InletOutlet.ParabolicProfileDeliversFlux
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from InletOutlet
[ RUN      ] InletOutlet.ParabolicProfileDeliversFlux
plane y= 1: flux / prescribed - 1 = -5.48e-08
plane y=12: flux / prescribed - 1 = +1.74e-07
plane y=24: flux / prescribed - 1 = +2.54e-07
plane y=36: flux / prescribed - 1 = +2.33e-07
plane y=46: flux / prescribed - 1 = +2.00e-07
[       OK ] InletOutlet.ParabolicProfileDeliversFlux (166132 ms)
[----------] 1 test from InletOutlet (166134 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (166134 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="InletOutlet.PlugProfileDeliversFlux" classname="InletOutlet.PlugProfileDeliversFlux" time="166.534" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = InletOutlet.PlugProfileDeliversFlux
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from InletOutlet
[ RUN      ] InletOutlet.PlugProfileDeliversFlux
plane y= 1: flux / prescribed - 1 = -1.97e-08
plane y=12: flux / prescribed - 1 = +4.81e-08
plane y=24: flux / prescribed - 1 = +1.12e-07
plane y=36: flux / prescribed - 1 = +1.11e-07
plane y=46: flux / prescribed - 1 = +6.60e-08
[       OK ] InletOutlet.PlugProfileDeliversFlux (166520 ms)
[----------] 1 test from InletOutlet (166521 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (166522 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="StraightDevice.PressureGradientMatchesDuctSeries" classname="StraightDevice.PressureGradientMatchesDuctSeries" time="4.4684" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = StraightDevice.PressureGradientMatchesDuctSeries
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from StraightDevice
[ RUN      ] StraightDevice.PressureGradientMatchesDuctSeries
step 1737/3750 ( 46%)  t = 0.0004632 s  55.58 MLUPS  ETA 2 s
step 3487/3750 ( 93%)  t = 0.0009299 s  55.78 MLUPS  ETA 0 s
step 3750/3750 (100%)  t = 0.001 s  55.76 MLUPS  ETA 0 s
channel 0: flux 3.05447e-12 m^3/s, gradient 5.39350e+05 Pa/m, duct series 5.43202e+05 Pa/m, error -0.709%
channel 1: flux 3.22793e-12 m^3/s, gradient 5.70762e+05 Pa/m, duct series 5.74050e+05 Pa/m, error -0.573%
channel 2: flux 3.22793e-12 m^3/s, gradient 5.70762e+05 Pa/m, duct series 5.74050e+05 Pa/m, error -0.573%
channel 3: flux 3.05447e-12 m^3/s, gradient 5.39350e+05 Pa/m, duct series 5.43202e+05 Pa/m, error -0.709%
[       OK ] StraightDevice.PressureGradientMatchesDuctSeries (4424 ms)
[----------] 1 test from Str...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="Restart.BoxCaseDoubleIsBitForBit" classname="Restart.BoxCaseDoubleIsBitForBit" time="0.156418" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Restart.BoxCaseDoubleIsBitForBit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Restart
[ RUN      ] Restart.BoxCaseDoubleIsBitForBit
step 40/40 (100%)  t = 4e-06 s  8.07 MLUPS  ETA 0 s
step 20/20 (100%)  t = 2e-06 s  1.82 MLUPS  ETA 0 s
step 20/20 (100%)  t = 2e-06 s  8.87 MLUPS  ETA 0 s
[       OK ] Restart.BoxCaseDoubleIsBitForBit (105 ms)
[----------] 1 test from Restart (105 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (106 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Restart.BoxCaseSingleIsBitForBit" classname="Restart.BoxCaseSingleIsBitForBit" time="0.146954" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Restart.BoxCaseSingleIsBitForBit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Restart
[ RUN      ] Restart.BoxCaseSingleIsBitForBit
step 40/40 (100%)  t = 4e-06 s  7.56 MLUPS  ETA 0 s
step 20/20 (100%)  t = 2e-06 s  1.65 MLUPS  ETA 0 s
step 20/20 (100%)  t = 2e-06 s  9.00 MLUPS  ETA 0 s
[       OK ] Restart.BoxCaseSingleIsBitForBit (102 ms)
[----------] 1 test from Restart (102 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (103 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Restart.DeviceCaseIsBitForBit" classname="Restart.DeviceCaseIsBitForBit" time="0.4502" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Restart.DeviceCaseIsBitForBit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Restart
[ RUN      ] Restart.DeviceCaseIsBitForBit
step 40/40 (100%)  t = 1.067e-05 s  40.69 MLUPS  ETA 0 s
step 20/20 (100%)  t = 5.333e-06 s  16.29 MLUPS  ETA 0 s
step 20/20 (100%)  t = 5.333e-06 s  43.60 MLUPS  ETA 0 s
[       OK ] Restart.DeviceCaseIsBitForBit (408 ms)
[----------] 1 test from Restart (408 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (409 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Restart.CoupledFeedIsBitForBit" classname="Restart.CoupledFeedIsBitForBit" time="3.12021" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Restart.CoupledFeedIsBitForBit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Restart
[ RUN      ] Restart.CoupledFeedIsBitForBit
step 600/600 (100%)  t = 0.0002083 s  37.90 MLUPS  ETA 0 s
step 300/300 (100%)  t = 0.0001042 s  36.98 MLUPS  ETA 0 s
step 300/300 (100%)  t = 0.0001042 s  40.20 MLUPS  ETA 0 s
[       OK ] Restart.CoupledFeedIsBitForBit (3073 ms)
[----------] 1 test from Restart (3073 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (3074 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Restart.RefusesACheckpointOfAnotherGrid" classname="Restart.RefusesACheckpointOfAnotherGrid" time="0.135583" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Restart.RefusesACheckpointOfAnotherGrid
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Restart
[ RUN      ] Restart.RefusesACheckpointOfAnotherGrid
step 10/10 (100%)  t = 1e-06 s  0.41 MLUPS  ETA 0 s
[       OK ] Restart.RefusesACheckpointOfAnotherGrid (89 ms)
[----------] 1 test from Restart (89 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (89 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
</testsuite>
