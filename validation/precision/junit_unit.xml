<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="218"
	failures="4"
	disabled="0"
	skipped="0"
	hostname=""
	time="43"
	timestamp="2026-12-18T17:03:12"
	>
	<testcase name="Quantity.ParsesCommonUnits" classname="Quantity.ParsesCommonUnits" time="0.012934" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Quantity.ParsesCommonUnits
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Quantity
[ RUN      ] Quantity.ParsesCommonUnits
[       OK ] Quantity.ParsesCommonUnits (0 ms)
[----------] 1 test from Quantity (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Quantity.RejectsMalformedText" classname="Quantity.RejectsMalformedText" time="0.0109869" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Quantity.RejectsMalformedText
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Quantity
[ RUN      ] Quantity.RejectsMalformedText
[       OK ] Quantity.RejectsMalformedText (0 ms)
[----------] 1 test from Quantity (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Quantity.DescribesDimensions" classname="Quantity.DescribesDimensions" time="0.0092628" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Quantity.DescribesDimensions
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Quantity
[ RUN      ] Quantity.DescribesDimensions
[       OK ] Quantity.DescribesDimensions (0 ms)
[----------] 1 test from Quantity (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Units.TimeStepFromTau" classname="Units.TimeStepFromTau" time="0.0130625" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Units.TimeStepFromTau
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Units
[ RUN      ] Units.TimeStepFromTau
[       OK ] Units.TimeStepFromTau (0 ms)
[----------] 1 test from Units (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Units.ConversionsRoundTrip" classname="Units.ConversionsRoundTrip" time="0.0108384" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Units.ConversionsRoundTrip
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Units
[ RUN      ] Units.ConversionsRoundTrip
[       OK ] Units.ConversionsRoundTrip (0 ms)
[----------] 1 test from Units (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Units.RejectsNonPositiveScales" classname="Units.RejectsNonPositiveScales" time="0.0114742" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Units.RejectsNonPositiveScales
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Units
[ RUN      ] Units.RejectsNonPositiveScales
[       OK ] Units.RejectsNonPositiveScales (0 ms)
[----------] 1 test from Units (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Box.FaceEdgeCornerAndInside" classname="Box.FaceEdgeCornerAndInside" time="0.00946895" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Box.FaceEdgeCornerAndInside
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Box
[ RUN      ] Box.FaceEdgeCornerAndInside
[       OK ] Box.FaceEdgeCornerAndInside (0 ms)
[----------] 1 test from Box (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="HalfSpace.SignedDistance" classname="HalfSpace.SignedDistance" time="0.0109831" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = HalfSpace.SignedDistance
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from HalfSpace
[ RUN      ] HalfSpace.SignedDistance
[       OK ] HalfSpace.SignedDistance (0 ms)
[----------] 1 test from HalfSpace (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Cylinder.MantleCapAndRim" classname="Cylinder.MantleCapAndRim" time="0.0090089" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Cylinder.MantleCapAndRim
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Cylinder
[ RUN      ] Cylinder.MantleCapAndRim
[       OK ] Cylinder.MantleCapAndRim (0 ms)
[----------] 1 test from Cylinder (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Geometry.NearestOfAUnion" classname="Geometry.NearestOfAUnion" time="0.0104233" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Geometry.NearestOfAUnion
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Geometry
[ RUN      ] Geometry.NearestOfAUnion
[       OK ] Geometry.NearestOfAUnion (0 ms)
[----------] 1 test from Geometry (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Devices.LayoutOfTheThreeKinds" classname="Devices.LayoutOfTheThreeKinds" time="0.00906383" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Devices.LayoutOfTheThreeKinds
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Devices
[ RUN      ] Devices.LayoutOfTheThreeKinds
[       OK ] Devices.LayoutOfTheThreeKinds (0 ms)
[----------] 1 test from Devices (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Devices.VoxelisedSolidVolumeMatchesPillars" classname="Devices.VoxelisedSolidVolumeMatchesPillars" time="0.0179818" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Devices.VoxelisedSolidVolumeMatchesPillars
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Devices
[ RUN      ] Devices.VoxelisedSolidVolumeMatchesPillars
[       OK ] Devices.VoxelisedSolidVolumeMatchesPillars (7 ms)
[----------] 1 test from Devices (7 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (7 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Dlvo.DebyeLengthAndInteractionConstants" classname="Dlvo.DebyeLengthAndInteractionConstants" time="0.0106361" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Dlvo.DebyeLengthAndInteractionConstants
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Dlvo
[ RUN      ] Dlvo.DebyeLengthAndInteractionConstants
[       OK ] Dlvo.DebyeLengthAndInteractionConstants (0 ms)
[----------] 1 test from Dlvo (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Dlvo.ParticleWallProfileMatchesCheckValues" classname="Dlvo.ParticleWallProfileMatchesCheckValues" time="0.0136738" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Dlvo.ParticleWallProfileMatchesCheckValues
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Dlvo
[ RUN      ] Dlvo.ParticleWallProfileMatchesCheckValues
[       OK ] Dlvo.ParticleWallProfileMatchesCheckValues (4 ms)
[----------] 1 test from Dlvo (4 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (4 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Dlvo.ParticleParticleProfileMatchesCheckValues" classname="Dlvo.ParticleParticleProfileMatchesCheckValues" time="0.0142427" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Dlvo.ParticleParticleProfileMatchesCheckValues
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Dlvo
[ RUN      ] Dlvo.ParticleParticleProfileMatchesCheckValues
[       OK ] Dlvo.ParticleParticleProfileMatchesCheckValues (1 ms)
[----------] 1 test from Dlvo (1 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Dlvo.HamakerFormsDifferByAFewPercent" classname="Dlvo.HamakerFormsDifferByAFewPercent" time="0.0152818" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Dlvo.HamakerFormsDifferByAFewPercent
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Dlvo
[ RUN      ] Dlvo.HamakerFormsDifferByAFewPercent
[       OK ] Dlvo.HamakerFormsDifferByAFewPercent (7 ms)
[----------] 1 test from Dlvo (7 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (7 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Dlvo.ForceIsMinusEnergyDerivativeForEveryVariant" classname="Dlvo.ForceIsMinusEnergyDerivativeForEveryVariant" time="0.0102648" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Dlvo.ForceIsMinusEnergyDerivativeForEveryVariant
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Dlvo
[ RUN      ] Dlvo.ForceIsMinusEnergyDerivativeForEveryVariant
[       OK ] Dlvo.ForceIsMinusEnergyDerivativeForEveryVariant (0 ms)
[----------] 1 test from Dlvo (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Dlvo.ForceIsConstantBelowTheCutoff" classname="Dlvo.ForceIsConstantBelowTheCutoff" time="0.0100702" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Dlvo.ForceIsConstantBelowTheCutoff
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Dlvo
[ RUN      ] Dlvo.ForceIsConstantBelowTheCutoff
[       OK ] Dlvo.ForceIsConstantBelowTheCutoff (0 ms)
[----------] 1 test from Dlvo (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DlvoSwitch.ReachIsWhereTheFarFieldFallsBelowTheDragShare" classname="DlvoSwitch.ReachIsWhereTheFarFieldFallsBelowTheDragShare" time="0.0116345" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DlvoSwitch.ReachIsWhereTheFarFieldFallsBelowTheDragShare
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DlvoSwitch
[ RUN      ] DlvoSwitch.ReachIsWhereTheFarFieldFallsBelowTheDragShare
[       OK ] DlvoSwitch.ReachIsWhereTheFarFieldFallsBelowTheDragShare (2 ms)
[----------] 1 test from DlvoSwitch (2 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DlvoSwitch.WellsAreUntouchedAndForceStaysTheEnergyDerivative" classname="DlvoSwitch.WellsAreUntouchedAndForceStaysTheEnergyDerivative" time="0.0173869" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DlvoSwitch.WellsAreUntouchedAndForceStaysTheEnergyDerivative
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DlvoSwitch
[ RUN      ] DlvoSwitch.WellsAreUntouchedAndForceStaysTheEnergyDerivative
[       OK ] DlvoSwitch.WellsAreUntouchedAndForceStaysTheEnergyDerivative (8 ms)
[----------] 1 test from DlvoSwitch (8 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (8 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Hertz.ImpactOverlapAndDurationMatchTheory" classname="Hertz.ImpactOverlapAndDurationMatchTheory" time="0.0606372" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Hertz.ImpactOverlapAndDurationMatchTheory
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Hertz
[ RUN      ] Hertz.ImpactOverlapAndDurationMatchTheory
[       OK ] Hertz.ImpactOverlapAndDurationMatchTheory (50 ms)
[----------] 1 test from Hertz (50 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (51 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Hertz.RestitutionIsTable1OverTwoDecades" classname="Hertz.RestitutionIsTable1OverTwoDecades" time="0.156211" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Hertz.RestitutionIsTable1OverTwoDecades
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Hertz
[ RUN      ] Hertz.RestitutionIsTable1OverTwoDecades
[       OK ] Hertz.RestitutionIsTable1OverTwoDecades (140 ms)
[----------] 1 test from Hertz (140 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (141 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Tangential.SticksBelowCoulombAndSlidesAbove" classname="Tangential.SticksBelowCoulombAndSlidesAbove" time="0.55412" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Tangential.SticksBelowCoulombAndSlidesAbove
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Tangential
[ RUN      ] Tangential.SticksBelowCoulombAndSlidesAbove
[       OK ] Tangential.SticksBelowCoulombAndSlidesAbove (543 ms)
[----------] 1 test from Tangential (543 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (544 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Tangential.SlidingSphereReachesRollingAtFiveSevenths" classname="Tangential.SlidingSphereReachesRollingAtFiveSevenths" time="0.0872882" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Tangential.SlidingSphereReachesRollingAtFiveSevenths
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Tangential
[ RUN      ] Tangential.SlidingSphereReachesRollingAtFiveSevenths
[       OK ] Tangential.SlidingSphereReachesRollingAtFiveSevenths (77 ms)
[----------] 1 test from Tangential (77 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (77 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="RollingFriction.CdtDeceleratesAtFiveSeventhsMuRG" classname="RollingFriction.CdtDeceleratesAtFiveSeventhsMuRG" time="0.149441" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = RollingFriction.CdtDeceleratesAtFiveSeventhsMuRG
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from RollingFriction
[ RUN      ] RollingFriction.CdtDeceleratesAtFiveSeventhsMuRG
[       OK ] RollingFriction.CdtDeceleratesAtFiveSeventhsMuRG (136 ms)
[----------] 1 test from RollingFriction (136 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (136 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="RollingFriction.EpsdBringsARollingSphereToRest" classname="RollingFriction.EpsdBringsARollingSphereToRest" time="2.6669" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = RollingFriction.EpsdBringsARollingSphereToRest
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from RollingFriction
[ RUN      ] RollingFriction.EpsdBringsARollingSphereToRest
[       OK ] RollingFriction.EpsdBringsARollingSphereToRest (2656 ms)
[----------] 1 test from RollingFriction (2656 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2656 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="RollingFriction.CdtStopsRollingWithoutChatter" classname="RollingFriction.CdtStopsRollingWithoutChatter" time="2.65244" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = RollingFriction.CdtStopsRollingWithoutChatter
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from RollingFriction
[ RUN      ] RollingFriction.CdtStopsRollingWithoutChatter
[       OK ] RollingFriction.CdtStopsRollingWithoutChatter (2640 ms)
[----------] 1 test from RollingFriction (2641 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2641 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Inserter.RateAndNoOverlap" classname="Inserter.RateAndNoOverlap" time="0.00960555" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Inserter.RateAndNoOverlap
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Inserter
[ RUN      ] Inserter.RateAndNoOverlap
[       OK ] Inserter.RateAndNoOverlap (0 ms)
[----------] 1 test from Inserter (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Inserter.FullRegionDelaysWithoutLoss" classname="Inserter.FullRegionDelaysWithoutLoss" time="0.00794394" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Inserter.FullRegionDelaysWithoutLoss
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Inserter
[ RUN      ] Inserter.FullRegionDelaysWithoutLoss
[       OK ] Inserter.FullRegionDelaysWithoutLoss (0 ms)
[----------] 1 test from Inserter (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Inserter.RestartsBitForBit" classname="Inserter.RestartsBitForBit" time="0.0152834" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Inserter.RestartsBitForBit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Inserter
[ RUN      ] Inserter.RestartsBitForBit
[       OK ] Inserter.RestartsBitForBit (0 ms)
[----------] 1 test from Inserter (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (3 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="RemoveParticles.RenumbersAndKeepsHistories" classname="RemoveParticles.RenumbersAndKeepsHistories" time="0.0116684" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = RemoveParticles.RenumbersAndKeepsHistories
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from RemoveParticles
[ RUN      ] RemoveParticles.RenumbersAndKeepsHistories
[       OK ] RemoveParticles.RenumbersAndKeepsHistories (3 ms)
[----------] 1 test from RemoveParticles (3 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (3 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DemState.RestoresBitForBit" classname="DemState.RestoresBitForBit" time="0.0203694" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DemState.RestoresBitForBit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DemState
[ RUN      ] DemState.RestoresBitForBit
[       OK ] DemState.RestoresBitForBit (9 ms)
[----------] 1 test from DemState (9 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (9 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Neighbours.EqualToBruteForceInClosedAndPeriodicBoxes" classname="Neighbours.EqualToBruteForceInClosedAndPeriodicBoxes" time="0.0157217" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Neighbours.EqualToBruteForceInClosedAndPeriodicBoxes
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Neighbours
[ RUN      ] Neighbours.EqualToBruteForceInClosedAndPeriodicBoxes
[       OK ] Neighbours.EqualToBruteForceInClosedAndPeriodicBoxes (4 ms)
[----------] 1 test from Neighbours (4 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (4 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Neighbours.HugeBoxNeedsMemoryOnlyForItsParticles" classname="Neighbours.HugeBoxNeedsMemoryOnlyForItsParticles" time="0.00910208" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Neighbours.HugeBoxNeedsMemoryOnlyForItsParticles
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Neighbours
[ RUN      ] Neighbours.HugeBoxNeedsMemoryOnlyForItsParticles
[       OK ] Neighbours.HugeBoxNeedsMemoryOnlyForItsParticles (0 ms)
[----------] 1 test from Neighbours (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DlvoWells.MatchTheStudysProfile" classname="DlvoWells.MatchTheStudysProfile" time="0.0116106" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DlvoWells.MatchTheStudysProfile
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DlvoWells
[ RUN      ] DlvoWells.MatchTheStudysProfile
[       OK ] DlvoWells.MatchTheStudysProfile (0 ms)
[----------] 1 test from DlvoWells (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="FoulingMonitor.CollisionPushesThroughTheBarrier" classname="FoulingMonitor.CollisionPushesThroughTheBarrier" time="0.332353" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = FoulingMonitor.CollisionPushesThroughTheBarrier
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from FoulingMonitor
[ RUN      ] FoulingMonitor.CollisionPushesThroughTheBarrier
[       OK ] FoulingMonitor.CollisionPushesThroughTheBarrier (320 ms)
[----------] 1 test from FoulingMonitor (320 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (321 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="FoulingMonitor.ChanceRateOfTheCollisionCriterion" classname="FoulingMonitor.ChanceRateOfTheCollisionCriterion" time="0.22951" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = FoulingMonitor.ChanceRateOfTheCollisionCriterion
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from FoulingMonitor
[ RUN      ] FoulingMonitor.ChanceRateOfTheCollisionCriterion
[       OK ] FoulingMonitor.ChanceRateOfTheCollisionCriterion (218 ms)
[----------] 1 test from FoulingMonitor (218 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (218 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="FoulingMonitor.LoadAlonePushesThroughUnassisted" classname="FoulingMonitor.LoadAlonePushesThroughUnassisted" time="0.319383" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = FoulingMonitor.LoadAlonePushesThroughUnassisted
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from FoulingMonitor
[ RUN      ] FoulingMonitor.LoadAlonePushesThroughUnassisted
[       OK ] FoulingMonitor.LoadAlonePushesThroughUnassisted (307 ms)
[----------] 1 test from FoulingMonitor (307 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (308 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="FoulingMonitor.GlidingAlongTheWall" classname="FoulingMonitor.GlidingAlongTheWall" time="1.76801" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = FoulingMonitor.GlidingAlongTheWall
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from FoulingMonitor
[ RUN      ] FoulingMonitor.GlidingAlongTheWall
[       OK ] FoulingMonitor.GlidingAlongTheWall (1758 ms)
[----------] 1 test from FoulingMonitor (1758 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1758 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="FoulingMonitor.DoubletTornOffAndCaughtAtAPillar" classname="FoulingMonitor.DoubletTornOffAndCaughtAtAPillar" time="13.8039" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = FoulingMonitor.DoubletTornOffAndCaughtAtAPillar
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from FoulingMonitor
[ RUN      ] FoulingMonitor.DoubletTornOffAndCaughtAtAPillar
[       OK ] FoulingMonitor.DoubletTornOffAndCaughtAtAPillar (13792 ms)
[----------] 1 test from FoulingMonitor (13793 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (13794 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="FoulingMonitor.RestoresBitForBit" classname="FoulingMonitor.RestoresBitForBit" time="27.0048" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = FoulingMonitor.RestoresBitForBit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from FoulingMonitor
[ RUN      ] FoulingMonitor.RestoresBitForBit
[       OK ] FoulingMonitor.RestoresBitForBit (26990 ms)
[----------] 1 test from FoulingMonitor (26990 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (26991 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="FoulingMonitor.EdgeAdsorptionFlagged" classname="FoulingMonitor.EdgeAdsorptionFlagged" time="0.00958928" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = FoulingMonitor.EdgeAdsorptionFlagged
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from FoulingMonitor
[ RUN      ] FoulingMonitor.EdgeAdsorptionFlagged
[       OK ] FoulingMonitor.EdgeAdsorptionFlagged (0 ms)
[----------] 1 test from FoulingMonitor (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DeltaKernels.DiscreteMomentConditions" classname="DeltaKernels.DiscreteMomentConditions" time="0.0122533" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DeltaKernels.DiscreteMomentConditions
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DeltaKernels
[ RUN      ] DeltaKernels.DiscreteMomentConditions
[       OK ] DeltaKernels.DiscreteMomentConditions (0 ms)
[----------] 1 test from DeltaKernels (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Ibm.InterpolatesLinearFieldsExactly" classname="Ibm.InterpolatesLinearFieldsExactly" time="0.0116188" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Ibm.InterpolatesLinearFieldsExactly
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Ibm
[ RUN      ] Ibm.InterpolatesLinearFieldsExactly
[       OK ] Ibm.InterpolatesLinearFieldsExactly (0 ms)
[----------] 1 test from Ibm (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Ibm.SpreadingConservesForceAndIsAdjointToInterpolation" classname="Ibm.SpreadingConservesForceAndIsAdjointToInterpolation" time="0.0079083" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Ibm.SpreadingConservesForceAndIsAdjointToInterpolation
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Ibm
[ RUN      ] Ibm.SpreadingConservesForceAndIsAdjointToInterpolation
[       OK ] Ibm.SpreadingConservesForceAndIsAdjointToInterpolation (1 ms)
[----------] 1 test from Ibm (1 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Ibm.MarkersNextToSolidsKeepTheirForceOutOfTheSolid" classname="Ibm.MarkersNextToSolidsKeepTheirForceOutOfTheSolid" time="0.0129161" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Ibm.MarkersNextToSolidsKeepTheirForceOutOfTheSolid
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Ibm
[ RUN      ] Ibm.MarkersNextToSolidsKeepTheirForceOutOfTheSolid
[       OK ] Ibm.MarkersNextToSolidsKeepTheirForceOutOfTheSolid (0 ms)
[----------] 1 test from Ibm (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Ibm.RowFormOverACompactFieldIsBitIdenticalToTheListedForm" classname="Ibm.RowFormOverACompactFieldIsBitIdenticalToTheListedForm" time="0.0264349" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Ibm.RowFormOverACompactFieldIsBitIdenticalToTheListedForm
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Ibm
[ RUN      ] Ibm.RowFormOverACompactFieldIsBitIdenticalToTheListedForm
[       OK ] Ibm.RowFormOverACompactFieldIsBitIdenticalToTheListedForm (17 ms)
[----------] 1 test from Ibm (17 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (17 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="MarkerForcing.SolvedForcesLeaveNoSlipAtTheMarkers" classname="MarkerForcing.SolvedForcesLeaveNoSlipAtTheMarkers" time="0.0122091" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MarkerForcing.SolvedForcesLeaveNoSlipAtTheMarkers
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MarkerForcing
[ RUN      ] MarkerForcing.SolvedForcesLeaveNoSlipAtTheMarkers
[       OK ] MarkerForcing.SolvedForcesLeaveNoSlipAtTheMarkers (5 ms)
[----------] 1 test from MarkerForcing (5 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (5 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="MarkerForcing.ComplianceGivesNavierSlipAndBetterConditioning" classname="MarkerForcing.ComplianceGivesNavierSlipAndBetterConditioning" time="0.0163744" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MarkerForcing.ComplianceGivesNavierSlipAndBetterConditioning
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MarkerForcing
[ RUN      ] MarkerForcing.ComplianceGivesNavierSlipAndBetterConditioning
[       OK ] MarkerForcing.ComplianceGivesNavierSlipAndBetterConditioning (6 ms)
[----------] 1 test from MarkerForcing (6 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (6 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="MarkerForcing.TangentialComplianceSlipsWithoutPenetration" classname="MarkerForcing.TangentialComplianceSlipsWithoutPenetration" time="0.0123157" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MarkerForcing.TangentialComplianceSlipsWithoutPenetration
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MarkerForcing
[ RUN      ] MarkerForcing.TangentialComplianceSlipsWithoutPenetration
[       OK ] MarkerForcing.TangentialComplianceSlipsWithoutPenetration (4 ms)
[----------] 1 test from MarkerForcing (4 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (4 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="MarkerForcing.ResultDoesNotDependOnTheStartingGuess" classname="MarkerForcing.ResultDoesNotDependOnTheStartingGuess" time="0.0119667" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MarkerForcing.ResultDoesNotDependOnTheStartingGuess
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MarkerForcing
[ RUN      ] MarkerForcing.ResultDoesNotDependOnTheStartingGuess
[       OK ] MarkerForcing.ResultDoesNotDependOnTheStartingGuess (5 ms)
[----------] 1 test from MarkerForcing (5 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (5 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="MarkerForcing.CompactInterleavedFieldsSolveBitIdenticallyToTheGridsFields" classname="MarkerForcing.CompactInterleavedFieldsSolveBitIdenticallyToTheGridsFields" time="0.0152743" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MarkerForcing.CompactInterleavedFieldsSolveBitIdenticallyToTheGridsFields
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MarkerForcing
[ RUN      ] MarkerForcing.CompactInterleavedFieldsSolveBitIdenticallyToTheGridsFields
[       OK ] MarkerForcing.CompactInterleavedFieldsSolveBitIdenticallyToTheGridsFields (5 ms)
[----------] 1 test from MarkerForcing (5 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (5 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="MarkerForcing.BitwiseTheSameOnOneAndTwoThreads" classname="MarkerForcing.BitwiseTheSameOnOneAndTwoThreads" time="3.8336" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = MarkerForcing.BitwiseTheSameOnOneAndTwoThreads
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from MarkerForcing
[ RUN      ] MarkerForcing.BitwiseTheSameOnOneAndTwoThreads
[       OK ] MarkerForcing.BitwiseTheSameOnOneAndTwoThreads (3819 ms)
[----------] 1 test from MarkerForcing (3819 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (3819 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DemPairKernel.HertzForceIsEqualAndOppositeInTheBuffer" classname="DemPairKernel.HertzForceIsEqualAndOppositeInTheBuffer" time="0.0112382" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DemPairKernel.HertzForceIsEqualAndOppositeInTheBuffer
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DemPairKernel
[ RUN      ] DemPairKernel.HertzForceIsEqualAndOppositeInTheBuffer
[       OK ] DemPairKernel.HertzForceIsEqualAndOppositeInTheBuffer (0 ms)
[----------] 1 test from DemPairKernel (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="DemPairKernel.SeparatedPairAddsNothingAndDropsItsHistory" classname="DemPairKernel.SeparatedPairAddsNothingAndDropsItsHistory" time="0.0109497" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = DemPairKernel.SeparatedPairAddsNothingAndDropsItsHistory
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from DemPairKernel
[ RUN      ] DemPairKernel.SeparatedPairAddsNothingAndDropsItsHistory
[       OK ] DemPairKernel.SeparatedPairAddsNothingAndDropsItsHistory (0 ms)
[----------] 1 test from DemPairKernel (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="ResistanceSolve.MatchesADirectSolveOfTheAssembledSystem" classname="ResistanceSolve.MatchesADirectSolveOfTheAssembledSystem" time="0.0128611" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = ResistanceSolve.MatchesADirectSolveOfTheAssembledSystem
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from ResistanceSolve
[ RUN      ] ResistanceSolve.MatchesADirectSolveOfTheAssembledSystem
[       OK ] ResistanceSolve.MatchesADirectSolveOfTheAssembledSystem (0 ms)
[----------] 1 test from ResistanceSolve (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="ResistanceSolve.WithoutRotationalTermsTheAngularVelocitiesAreTheKicks" classname="ResistanceSolve.WithoutRotationalTermsTheAngularVelocitiesAreTheKicks" time="0.0120587" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = ResistanceSolve.WithoutRotationalTermsTheAngularVelocitiesAreTheKicks
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from ResistanceSolve
[ RUN      ] ResistanceSolve.WithoutRotationalTermsTheAngularVelocitiesAreTheKicks
[       OK ] ResistanceSolve.WithoutRotationalTermsTheAngularVelocitiesAreTheKicks (0 ms)
[----------] 1 test from ResistanceSolve (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="SphereMarkers.CoverTheRetractedSphereAtCellSpacing" classname="SphereMarkers.CoverTheRetractedSphereAtCellSpacing" time="0.0117527" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SphereMarkers.CoverTheRetractedSphereAtCellSpacing
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SphereMarkers
[ RUN      ] SphereMarkers.CoverTheRetractedSphereAtCellSpacing
[       OK ] SphereMarkers.CoverTheRetractedSphereAtCellSpacing (2 ms)
[----------] 1 test from SphereMarkers (2 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Memory.ImmersedBoundaryHoldsWhatItEstimates" classname="Memory.ImmersedBoundaryHoldsWhatItEstimates" time="0.0398508" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Memory.ImmersedBoundaryHoldsWhatItEstimates
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Memory
[ RUN      ] Memory.ImmersedBoundaryHoldsWhatItEstimates
[       OK ] Memory.ImmersedBoundaryHoldsWhatItEstimates (26 ms)
[----------] 1 test from Memory (26 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (27 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Memory.DemHoldsWhatItEstimates" classname="Memory.DemHoldsWhatItEstimates" time="0.0146944" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Memory.DemHoldsWhatItEstimates
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Memory
[ RUN      ] Memory.DemHoldsWhatItEstimates
[       OK ] Memory.DemHoldsWhatItEstimates (0 ms)
[----------] 1 test from Memory (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Memory.NoContactSpringsWithoutTangentialOrRollingFriction" classname="Memory.NoContactSpringsWithoutTangentialOrRollingFriction" time="0.0131212" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Memory.NoContactSpringsWithoutTangentialOrRollingFriction
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Memory
[ RUN      ] Memory.NoContactSpringsWithoutTangentialOrRollingFriction
[       OK ] Memory.NoContactSpringsWithoutTangentialOrRollingFriction (0 ms)
[----------] 1 test from Memory (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="InternalFluid.VolumeMomentumAndAngularMomentum" classname="InternalFluid.VolumeMomentumAndAngularMomentum" time="0.0350966" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = InternalFluid.VolumeMomentumAndAngularMomentum
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from InternalFluid
[ RUN      ] InternalFluid.VolumeMomentumAndAngularMomentum
[       OK ] InternalFluid.VolumeMomentumAndAngularMomentum (25 ms)
[----------] 1 test from InternalFluid (25 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (25 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="InternalFluid.SphereAcrossPeriodicFaceCountsWhole" classname="InternalFluid.SphereAcrossPeriodicFaceCountsWhole" time="0.0281062" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = InternalFluid.SphereAcrossPeriodicFaceCountsWhole
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from InternalFluid
[ RUN      ] InternalFluid.SphereAcrossPeriodicFaceCountsWhole
[       OK ] InternalFluid.SphereAcrossPeriodicFaceCountsWhole (17 ms)
[----------] 1 test from InternalFluid (17 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (17 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.LeadingNormalTermsMatchTheLaws" classname="Lubrication.LeadingNormalTermsMatchTheLaws" time="0.00835054" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.LeadingNormalTermsMatchTheLaws
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.LeadingNormalTermsMatchTheLaws
[       OK ] Lubrication.LeadingNormalTermsMatchTheLaws (0 ms)
[----------] 1 test from Lubrication (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.LogCoefficientsOfJeffreyAndOnishi" classname="Lubrication.LogCoefficientsOfJeffreyAndOnishi" time="0.00948662" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.LogCoefficientsOfJeffreyAndOnishi
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.LogCoefficientsOfJeffreyAndOnishi
[       OK ] Lubrication.LogCoefficientsOfJeffreyAndOnishi (0 ms)
[----------] 1 test from Lubrication (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.RotationalTermsOfGoldmanCoxBrennerAtAWall" classname="Lubrication.RotationalTermsOfGoldmanCoxBrennerAtAWall" time="0.0118233" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.RotationalTermsOfGoldmanCoxBrennerAtAWall
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.RotationalTermsOfGoldmanCoxBrennerAtAWall
[       OK ] Lubrication.RotationalTermsOfGoldmanCoxBrennerAtAWall (0 ms)
[----------] 1 test from Lubrication (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.PairRotationIsFreeAndEveryOtherMotionDissipates" classname="Lubrication.PairRotationIsFreeAndEveryOtherMotionDissipates" time="0.0092948" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.PairRotationIsFreeAndEveryOtherMotionDissipates
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.PairRotationIsFreeAndEveryOtherMotionDissipates
[       OK ] Lubrication.PairRotationIsFreeAndEveryOtherMotionDissipates (0 ms)
[----------] 1 test from Lubrication (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.SymmetricZeroAtCutoffAndFloored" classname="Lubrication.SymmetricZeroAtCutoffAndFloored" time="0.00793778" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.SymmetricZeroAtCutoffAndFloored
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.SymmetricZeroAtCutoffAndFloored
[       OK ] Lubrication.SymmetricZeroAtCutoffAndFloored (0 ms)
[----------] 1 test from Lubrication (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.SmoothSwitchIsContinuousMonotoneAndSharpAtContact" classname="Lubrication.SmoothSwitchIsContinuousMonotoneAndSharpAtContact" time="0.0123847" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.SmoothSwitchIsContinuousMonotoneAndSharpAtContact
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.SmoothSwitchIsContinuousMonotoneAndSharpAtContact
[       OK ] Lubrication.SmoothSwitchIsContinuousMonotoneAndSharpAtContact (0 ms)
[----------] 1 test from Lubrication (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.NormalAndTangentialModesSwitchOnAtTheirOwnGaps" classname="Lubrication.NormalAndTangentialModesSwitchOnAtTheirOwnGaps" time="0.00956204" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.NormalAndTangentialModesSwitchOnAtTheirOwnGaps
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.NormalAndTangentialModesSwitchOnAtTheirOwnGaps
[       OK ] Lubrication.NormalAndTangentialModesSwitchOnAtTheirOwnGaps (0 ms)
[----------] 1 test from Lubrication (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.SmoothSwitchBelowTwiceTheCutoffIsRefused" classname="Lubrication.SmoothSwitchBelowTwiceTheCutoffIsRefused" time="0.00946301" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.SmoothSwitchBelowTwiceTheCutoffIsRefused
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.SmoothSwitchBelowTwiceTheCutoffIsRefused
[       OK ] Lubrication.SmoothSwitchBelowTwiceTheCutoffIsRefused (0 ms)
[----------] 1 test from Lubrication (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.DemPairForceIsTheLawAndEqualAndOpposite" classname="Lubrication.DemPairForceIsTheLawAndEqualAndOpposite" time="0.01085" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.DemPairForceIsTheLawAndEqualAndOpposite
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.DemPairForceIsTheLawAndEqualAndOpposite
[       OK ] Lubrication.DemPairForceIsTheLawAndEqualAndOpposite (0 ms)
[----------] 1 test from Lubrication (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Lubrication.ImplicitDrainageIsQuasiStaticDownToTheFloor" classname="Lubrication.ImplicitDrainageIsQuasiStaticDownToTheFloor" time="0.909757" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Lubrication.ImplicitDrainageIsQuasiStaticDownToTheFloor
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Lubrication
[ RUN      ] Lubrication.ImplicitDrainageIsQuasiStaticDownToTheFloor
[       OK ] Lubrication.ImplicitDrainageIsQuasiStaticDownToTheFloor (898 ms)
[----------] 1 test from Lubrication (898 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (899 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="SubstepDrag.SteadyStokesLimitAndOscillatoryValue" classname="SubstepDrag.SteadyStokesLimitAndOscillatoryValue" time="0.00727049" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SubstepDrag.SteadyStokesLimitAndOscillatoryValue
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SubstepDrag
[ RUN      ] SubstepDrag.SteadyStokesLimitAndOscillatoryValue
[       OK ] SubstepDrag.SteadyStokesLimitAndOscillatoryValue (0 ms)
[----------] 1 test from SubstepDrag (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="SubstepDrag.DemRelaxesTowardsTheReferenceExactly" classname="SubstepDrag.DemRelaxesTowardsTheReferenceExactly" time="0.0158974" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SubstepDrag.DemRelaxesTowardsTheReferenceExactly
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SubstepDrag
[ RUN      ] SubstepDrag.DemRelaxesTowardsTheReferenceExactly
[       OK ] SubstepDrag.DemRelaxesTowardsTheReferenceExactly (2 ms)
[----------] 1 test from SubstepDrag (2 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="BrennerSeries.MatchesTheReferenceTable" classname="BrennerSeries.MatchesTheReferenceTable" time="0.00979394" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = BrennerSeries.MatchesTheReferenceTable
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from BrennerSeries
[ RUN      ] BrennerSeries.MatchesTheReferenceTable
[       OK ] BrennerSeries.MatchesTheReferenceTable (0 ms)
[----------] 1 test from BrennerSeries (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="BrennerSeries.TendsToTheLubricationLimit" classname="BrennerSeries.TendsToTheLubricationLimit" time="0.00961118" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = BrennerSeries.TendsToTheLubricationLimit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from BrennerSeries
[ RUN      ] BrennerSeries.TendsToTheLubricationLimit
[       OK ] BrennerSeries.TendsToTheLubricationLimit (0 ms)
[----------] 1 test from BrennerSeries (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="KochHill.F0MatchesTheEvaluatedValues" classname="KochHill.F0MatchesTheEvaluatedValues" time="0.011785" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = KochHill.F0MatchesTheEvaluatedValues
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from KochHill
[ RUN      ] KochHill.F0MatchesTheEvaluatedValues
[       OK ] KochHill.F0MatchesTheEvaluatedValues (0 ms)
[----------] 1 test from KochHill (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="KochHill.RealDivisionNotIntegerTwo" classname="KochHill.RealDivisionNotIntegerTwo" time="0.00911863" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = KochHill.RealDivisionNotIntegerTwo
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from KochHill
[ RUN      ] KochHill.RealDivisionNotIntegerTwo
[       OK ] KochHill.RealDivisionNotIntegerTwo (0 ms)
[----------] 1 test from KochHill (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="KochHill.InertialTermAndBranches" classname="KochHill.InertialTermAndBranches" time="0.0120659" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = KochHill.InertialTermAndBranches
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from KochHill
[ RUN      ] KochHill.InertialTermAndBranches
[       OK ] KochHill.InertialTermAndBranches (0 ms)
[----------] 1 test from KochHill (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Beetstra.StokesLimitAndReynoldsGrowth" classname="Beetstra.StokesLimitAndReynoldsGrowth" time="0.00925164" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Beetstra.StokesLimitAndReynoldsGrowth
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Beetstra
[ RUN      ] Beetstra.StokesLimitAndReynoldsGrowth
[       OK ] Beetstra.StokesLimitAndReynoldsGrowth (0 ms)
[----------] 1 test from Beetstra (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="HillKochLadd.DenseLimitAndStokesValue" classname="HillKochLadd.DenseLimitAndStokesValue" time="0.00644606" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = HillKochLadd.DenseLimitAndStokesValue
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from HillKochLadd
[ RUN      ] HillKochLadd.DenseLimitAndStokesValue
[       OK ] HillKochLadd.DenseLimitAndStokesValue (0 ms)
[----------] 1 test from HillKochLadd (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="HillKochLadd.OseenInTheDiluteLimit" classname="HillKochLadd.OseenInTheDiluteLimit" time="0.0114309" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = HillKochLadd.OseenInTheDiluteLimit
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from HillKochLadd
[ RUN      ] HillKochLadd.OseenInTheDiluteLimit
[       OK ] HillKochLadd.OseenInTheDiluteLimit (0 ms)
[----------] 1 test from HillKochLadd (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="HillKochLadd.PiecesMeetContinuously" classname="HillKochLadd.PiecesMeetContinuously" time="0.0127185" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = HillKochLadd.PiecesMeetContinuously
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from HillKochLadd
[ RUN      ] HillKochLadd.PiecesMeetContinuously
[       OK ] HillKochLadd.PiecesMeetContinuously (4 ms)
[----------] 1 test from HillKochLadd (4 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (4 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="HillKochLadd.InertialSlopeIsKochHillF3" classname="HillKochLadd.InertialSlopeIsKochHillF3" time="0.0108112" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = HillKochLadd.InertialSlopeIsKochHillF3
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from HillKochLadd
[ RUN      ] HillKochLadd.InertialSlopeIsKochHillF3
[       OK ] HillKochLadd.InertialSlopeIsKochHillF3 (0 ms)
[----------] 1 test from HillKochLadd (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="ParticleRemoval.OthersContinueWithoutAJump" classname="ParticleRemoval.OthersContinueWithoutAJump" time="0.162589" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = ParticleRemoval.OthersContinueWithoutAJump
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from ParticleRemoval
[ RUN      ] ParticleRemoval.OthersContinueWithoutAJump
[       OK ] ParticleRemoval.OthersContinueWithoutAJump (150 ms)
[----------] 1 test from ParticleRemoval (151 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (151 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="SweepKernels.VectorEqualsReferenceForEveryBoundaryKind" classname="SweepKernels.VectorEqualsReferenceForEveryBoundaryKind" time="1.18671" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SweepKernels.VectorEqualsReferenceForEveryBoundaryKind
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SweepKernels
[ RUN      ] SweepKernels.VectorEqualsReferenceForEveryBoundaryKind
[       OK ] SweepKernels.VectorEqualsReferenceForEveryBoundaryKind (1177 ms)
[----------] 1 test from SweepKernels (1177 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1177 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="SweepKernels.VectorEqualsReferenceWithTheImmersedBoundary" classname="SweepKernels.VectorEqualsReferenceWithTheImmersedBoundary" time="0.530929" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = SweepKernels.VectorEqualsReferenceWithTheImmersedBoundary
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from SweepKernels
[ RUN      ] SweepKernels.VectorEqualsReferenceWithTheImmersedBoundary
[       OK ] SweepKernels.VectorEqualsReferenceWithTheImmersedBoundary (518 ms)
[----------] 1 test from SweepKernels (518 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (519 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Case.ParsesValuesToSi" classname="Case.ParsesValuesToSi" time="0.0139465" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Case.ParsesValuesToSi
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Case
[ RUN      ] Case.ParsesValuesToSi
[       OK ] Case.ParsesValuesToSi (0 ms)
[----------] 1 test from Case (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Case.ErrorsNameFileLineKeyAndValidRange" classname="Case.ErrorsNameFileLineKeyAndValidRange" time="0.012442" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Case.ErrorsNameFileLineKeyAndValidRange
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Case
[ RUN      ] Case.ErrorsNameFileLineKeyAndValidRange
[       OK ] Case.ErrorsNameFileLineKeyAndValidRange (0 ms)
[----------] 1 test from Case (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Case.OverridesApplyAndAreNamedInErrors" classname="Case.OverridesApplyAndAreNamedInErrors" time="0.00993497" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Case.OverridesApplyAndAreNamedInErrors
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Case
[ RUN      ] Case.OverridesApplyAndAreNamedInErrors
[       OK ] Case.OverridesApplyAndAreNamedInErrors (0 ms)
[----------] 1 test from Case (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Case.RejectsBothViscosities" classname="Case.RejectsBothViscosities" time="0.00944884" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Case.RejectsBothViscosities
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Case
[ RUN      ] Case.RejectsBothViscosities
[       OK ] Case.RejectsBothViscosities (0 ms)
[----------] 1 test from Case (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Case.QuotedDottedKeysAreRefusedNotIgnored" classname="Case.QuotedDottedKeysAreRefusedNotIgnored" time="0.0143125" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Case.QuotedDottedKeysAreRefusedNotIgnored
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Case
[ RUN      ] Case.QuotedDottedKeysAreRefusedNotIgnored
[       OK ] Case.QuotedDottedKeysAreRefusedNotIgnored (0 ms)
[----------] 1 test from Case (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Case.IndexedOverridesReplaceOneElement" classname="Case.IndexedOverridesReplaceOneElement" time="0.0125967" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Case.IndexedOverridesReplaceOneElement
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Case
[ RUN      ] Case.IndexedOverridesReplaceOneElement
[       OK ] Case.IndexedOverridesReplaceOneElement (1 ms)
[----------] 1 test from Case (1 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="PositionsFile.ReadsWholeFiniteNumbersUnderAHeader" classname="PositionsFile.ReadsWholeFiniteNumbersUnderAHeader" time="0.0136945" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = PositionsFile.ReadsWholeFiniteNumbersUnderAHeader
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from PositionsFile
[ RUN      ] PositionsFile.ReadsWholeFiniteNumbersUnderAHeader
[       OK ] PositionsFile.ReadsWholeFiniteNumbersUnderAHeader (1 ms)
[----------] 1 test from PositionsFile (1 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="PositionsFile.RefusesWhatWouldBeSilentNonsense" classname="PositionsFile.RefusesWhatWouldBeSilentNonsense" time="0.0213326" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = PositionsFile.RefusesWhatWouldBeSilentNonsense
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from PositionsFile
[ RUN      ] PositionsFile.RefusesWhatWouldBeSilentNonsense
[       OK ] PositionsFile.RefusesWhatWouldBeSilentNonsense (5 ms)
[----------] 1 test from PositionsFile (5 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (5 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="OutputSafety.TemporaryNamesAreUniquePerProcessAndCall" classname="OutputSafety.TemporaryNamesAreUniquePerProcessAndCall" time="0.0447448" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = OutputSafety.TemporaryNamesAreUniquePerProcessAndCall
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from OutputSafety
[ RUN      ] OutputSafety.TemporaryNamesAreUniquePerProcessAndCall
[       OK ] OutputSafety.TemporaryNamesAreUniquePerProcessAndCall (0 ms)
[----------] 1 test from OutputSafety (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="OutputSafety.FullDiskNamesTheFileKeepsTheOldOneLeavesNoTemporary" classname="OutputSafety.FullDiskNamesTheFileKeepsTheOldOneLeavesNoTemporary" time="0.0480363" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = OutputSafety.FullDiskNamesTheFileKeepsTheOldOneLeavesNoTemporary
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from OutputSafety
[ RUN      ] OutputSafety.FullDiskNamesTheFileKeepsTheOldOneLeavesNoTemporary
[       OK ] OutputSafety.FullDiskNamesTheFileKeepsTheOldOneLeavesNoTemporary (1 ms)
[----------] 1 test from OutputSafety (1 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (3 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="OutputSafety.VtkWriterFailureIsCaughtThoughWriteReturnsSuccess" classname="OutputSafety.VtkWriterFailureIsCaughtThoughWriteReturnsSuccess" time="0.0670949" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = OutputSafety.VtkWriterFailureIsCaughtThoughWriteReturnsSuccess
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from OutputSafety
[ RUN      ] OutputSafety.VtkWriterFailureIsCaughtThoughWriteReturnsSuccess
[NON-XML-CHAR-0x1B][0m[NON-XML-CHAR-0x1B][31m2026-12-18 17:03:55.111 (   0.023s) [        D221BE40]       vtkExecutive.cxx:741    ERR| vtkCompositeDataPipeline (0x55ff0220ea00): Algorithm vtkXMLImageDataWriter (0x55ff021f51b0) returned failure for request: vtkInformation (0x55ff02230140)
  Debug: Off
  Modified Time: 282
  Reference Count: 1
  Registered Events: (none)
  Request: REQUEST_DATA
  FROM_OUTPUT_PORT: -1
  ALGORITHM_AFTER_FORWARD: 1
  FORWARD_DIRECTION: 0

[NON-XML-CHAR-0x1B][0m
[       OK ] OutputSafety.VtkWriterFailureIsCaughtThoughWriteReturnsSuccess (21 ms)
[----------] 1 test from OutputSafety (21 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (21 ms to...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="OutputSafety.Hdf5FullDiskNamesTheFile" classname="OutputSafety.Hdf5FullDiskNamesTheFile" time="0.0471247" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = OutputSafety.Hdf5FullDiskNamesTheFile
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from OutputSafety
[ RUN      ] OutputSafety.Hdf5FullDiskNamesTheFile
[       OK ] OutputSafety.Hdf5FullDiskNamesTheFile (7 ms)
[----------] 1 test from OutputSafety (7 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (7 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="OutputSafety.CheckpointWithAFlippedBitIsRefused" classname="OutputSafety.CheckpointWithAFlippedBitIsRefused" time="1.89042" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = OutputSafety.CheckpointWithAFlippedBitIsRefused
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from OutputSafety
[ RUN      ] OutputSafety.CheckpointWithAFlippedBitIsRefused
4664 bytes: 4348 flips refused (3618 as a corrupt checkpoint), 316 in unused space
[       OK ] OutputSafety.CheckpointWithAFlippedBitIsRefused (1841 ms)
[----------] 1 test from OutputSafety (1842 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1843 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="OutputSafety.OutputFolderIsLockedWhileHeld" classname="OutputSafety.OutputFolderIsLockedWhileHeld" time="0.0393568" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = OutputSafety.OutputFolderIsLockedWhileHeld
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from OutputSafety
[ RUN      ] OutputSafety.OutputFolderIsLockedWhileHeld
[       OK ] OutputSafety.OutputFolderIsLockedWhileHeld (0 ms)
[----------] 1 test from OutputSafety (1 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="D3Q19.MomentsAreIsotropicToFourthOrder" classname="D3Q19.MomentsAreIsotropicToFourthOrder" time="0.00720501" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = D3Q19.MomentsAreIsotropicToFourthOrder
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from D3Q19
[ RUN      ] D3Q19.MomentsAreIsotropicToFourthOrder
[       OK ] D3Q19.MomentsAreIsotropicToFourthOrder (0 ms)
[----------] 1 test from D3Q19 (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Mrt.BasisRowsAreOrthogonal" classname="Mrt.BasisRowsAreOrthogonal" time="0.0148096" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Mrt.BasisRowsAreOrthogonal
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Mrt
[ RUN      ] Mrt.BasisRowsAreOrthogonal
[       OK ] Mrt.BasisRowsAreOrthogonal (0 ms)
[----------] 1 test from Mrt (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Collision.EquilibriumIsAFixedPoint" classname="Collision.EquilibriumIsAFixedPoint" time="0.00909278" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Collision.EquilibriumIsAFixedPoint
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Collision
[ RUN      ] Collision.EquilibriumIsAFixedPoint
/work/main/tests/lbm/test_collision.cpp:91: Failure
The difference between f.velocity()[f.grid().interior(0, 0, 0)] and 0.05 is 8.8452835333985291e-11, which exceeds 1e-15, where
f.velocity()[f.grid().interior(0, 0, 0)] evaluates to 0.049999999911547167,
0.05 evaluates to 0.050000000000000003, and
1e-15 evaluates to 1.0000000000000001e-15.
/work/main/tests/lbm/test_collision.cpp:91: Failure
The difference between f.velocity()[f.grid().interior(0, 0, 0)] and 0.05 is 8.8452835333985291e-11, which exceeds 1e-15, where
f.velocity()[f.grid().interior(0, 0, 0)] evaluates to 0.049999999911547167,
0.05 evaluates to 0.050000000000000003, and
1e-15 evaluates to 1.0000000000000001e-15.
/work/main/tests/lbm/test_collision.cpp:91: Failure
The difference between f.velocity()[f.grid().interior(0, 0, 0)] and 0.05 is 1.0271941630612957e-10, which exceeds 1e-15, where
f.velocity()[f.grid().interior(0, 0, 0)] evaluates to 0.049999999897280586,
0.05 evaluates to 0.050000000000000003, and
1e-15 evaluates to 1.0000000000000001e-15.
[  FAILED  ] Collision.EquilibriumIsAFixedPoint (2 ms)
[----------] 1 test from Collision (2 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (2 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] Collision.EquilibriumIsAFixedPoint

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="Collision.GuoForcingAddsExactlyFPerCellPerStep" classname="Collision.GuoForcingAddsExactlyFPerCellPerStep" time="0.0125614" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Collision.GuoForcingAddsExactlyFPerCellPerStep
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Collision
[ RUN      ] Collision.GuoForcingAddsExactlyFPerCellPerStep
[       OK ] Collision.GuoForcingAddsExactlyFPerCellPerStep (3 ms)
[----------] 1 test from Collision (3 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (3 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Collision.MrtWithTrtRatesEqualsTrt" classname="Collision.MrtWithTrtRatesEqualsTrt" time="0.0204675" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Collision.MrtWithTrtRatesEqualsTrt
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Collision
[ RUN      ] Collision.MrtWithTrtRatesEqualsTrt
[       OK ] Collision.MrtWithTrtRatesEqualsTrt (8 ms)
[----------] 1 test from Collision (8 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (8 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Collision.SinglePrecisionStorageTracksDouble" classname="Collision.SinglePrecisionStorageTracksDouble" time="0.0178221" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Collision.SinglePrecisionStorageTracksDouble
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Collision
[ RUN      ] Collision.SinglePrecisionStorageTracksDouble
[       OK ] Collision.SinglePrecisionStorageTracksDouble (10 ms)
[----------] 1 test from Collision (10 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (10 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Collision.TrtRatesFromMagicParameter" classname="Collision.TrtRatesFromMagicParameter" time="0.012287" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Collision.TrtRatesFromMagicParameter
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Collision
[ RUN      ] Collision.TrtRatesFromMagicParameter
[       OK ] Collision.TrtRatesFromMagicParameter (0 ms)
[----------] 1 test from Collision (0 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (0 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Fluid.StreamedMomentsAreWhatTheSweepSees" classname="Fluid.StreamedMomentsAreWhatTheSweepSees" time="0.0130694" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Fluid.StreamedMomentsAreWhatTheSweepSees
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Fluid
[ RUN      ] Fluid.StreamedMomentsAreWhatTheSweepSees
[       OK ] Fluid.StreamedMomentsAreWhatTheSweepSees (1 ms)
[----------] 1 test from Fluid (1 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (1 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="app.good_case_checks" classname="app.good_case_checks" time="0.128311" status="run">
		<system-out>case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
check: ok

</system-out>
	</testcase>
	<testcase name="app.good_case_runs" classname="app.good_case_runs" time="0.139737" status="run">
		<system-out>step                     50 1
time_s                   5e-06 s
mean_ux_m_s              1.62495e-21 m/s
mean_uy_m_s              -0.00616852 m/s
mean_uz_m_s              0 m/s
max_speed_m_s            0.0101744 m/s
mass_change              0.000321902 1
pressure_drop_Pa         18.9665 Pa
outlet_flux_m3_s         1.66968e-13 m^3/s
case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -   ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.unknown_key" classname="app.unknown_key" time="0.122645" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/unknown_key.toml:8:21: key 'fluid.reference_velocty': unknown key (did you mean 'reference_velocity'?). Valid: keys in [fluid]: body_force_density, density, dynamic_viscosity, kinematic_viscosity, reference_velocity

</system-out>
	</testcase>
	<testcase name="app.misspelt_required_key" classname="app.misspelt_required_key" time="0.122278" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/misspelt_required_key.toml: key 'fluid.kinematic_viscosity': missing required key (found 'fluid.kinematic_viscositty': a misspelling?). Valid: a kinematic viscosity (m^2/s)

</system-out>
	</testcase>
	<testcase name="app.unknown_section" classname="app.unknown_section" time="0.12475" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/unknown_section.toml:31:1: key 'thermostat': unknown section. Valid: [boundaries], [case], [domain], [fluid], [initial], [inlet], [lbm], [outlet], [output], [run]

</system-out>
	</testcase>
	<testcase name="app.misspelt_section" classname="app.misspelt_section" time="0.126923" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/misspelt_section.toml: missing section [run] (end_time or steps); found [runn]: a misspelling?

</system-out>
	</testcase>
	<testcase name="app.tau_half" classname="app.tau_half" time="0.125525" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/tau_half.toml: lbm.tau: tau = 0.5 &lt;= 0.5 gives a zero or negative lattice viscosity; valid: tau &gt; 0.5 (0.55 .. 2 is the accurate range)

</system-out>
	</testcase>
	<testcase name="app.tau_half_run" classname="app.tau_half_run" time="0.130333" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/tau_half.toml: lbm.tau: tau = 0.5 &lt;= 0.5 gives a zero or negative lattice viscosity; valid: tau &gt; 0.5 (0.55 .. 2 is the accurate range)

</system-out>
	</testcase>
	<testcase name="app.negative_viscosity" classname="app.negative_viscosity" time="0.122036" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/negative_viscosity.toml:7:23: key 'fluid.kinematic_viscosity': value -1e-06 (SI) is out of range. Valid: [1e-09, 1] in SI units

</system-out>
	</testcase>
	<testcase name="app.zero_cells" classname="app.zero_cells" time="0.122098" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/zero_cells.toml:10:9: key 'domain.cells': component 0 = 0 is out of range. Valid: [nx, ny, nz], integers in [1, 1048576]

</system-out>
	</testcase>
	<testcase name="app.wrong_units" classname="app.wrong_units" time="0.125072" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/wrong_units.toml:22:17: key 'inlet.mean_velocity': wrong units: "4.5 mm" is a length (m). Valid: a velocity (m/s)

</system-out>
	</testcase>
	<testcase name="app.unknown_unit" classname="app.unknown_unit" time="0.127164" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/unknown_unit.toml:22:17: key 'inlet.mean_velocity': unknown unit 'furlong' (known: m cm mm um nm s ms us ns kg g mg K mol mmol L mL M mM N Pa kPa mPa J W A C V mV, combined with * / ^). Valid: a velocity (m/s), e.g. a number in SI units or a string such as "4.5 mm/s"

</system-out>
	</testcase>
	<testcase name="app.wrong_type" classname="app.wrong_type" time="0.124892" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/wrong_type.toml:10:9: key 'domain.cells': expected an array of three integers, got a string. Valid: [nx, ny, nz], integers in [1, 1048576]

</system-out>
	</testcase>
	<testcase name="app.syntax_error" classname="app.syntax_error" time="0.12697" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/syntax_error.toml:25:7: TOML syntax error: Error while parsing value: could not determine value type

</system-out>
	</testcase>
	<testcase name="app.bad_choice" classname="app.bad_choice" time="0.12767" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/bad_choice.toml:14:9: key 'boundaries.x_min': "slip" is not an option. Valid: one of "periodic", "wall", "velocity_inlet", "pressure_outlet"

</system-out>
	</testcase>
	<testcase name="app.unpaired_periodic" classname="app.unpaired_periodic" time="0.125216" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/unpaired_periodic.toml:19:9: key 'boundaries.z_max': face z_min is periodic but its partner is not. Valid: both faces of an axis periodic, or neither

</system-out>
	</testcase>
	<testcase name="app.both_tau_and_dt" classname="app.both_tau_and_dt" time="0.127542" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/both_tau_and_dt.toml:26:6: key 'lbm.dt': both tau and dt are given. Valid: exactly one: tau (relaxation time, &gt; 0.5) or dt (fluid time step, s)

</system-out>
	</testcase>
	<testcase name="app.mach_too_high" classname="app.mach_too_high" time="0.124776" status="run">
		<system-out>case good (/work/main/tests/app/bad_cases/mach_too_high.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            3 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.3 dx/dt
  lattice Mach        0.5196
  Reynolds            18 (length 6e-06 m)
  density variation   24 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
  [error] lattice Mach 0.5196 (u = 0.3 dx/dt from inlet.mean_velocity (peak of the profile)) &gt; 0.3: compressibility errors dominate; valid: Mach &lt;= 0.3 (&lt;= 0.1 for accuracy) — lower lbm.dt or tau, or refine dx
  [warning] the estimated pressure drop 8000 Pa makes the lattice density...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.inlet_without_face" classname="app.inlet_without_face" time="0.124798" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/inlet_without_face.toml:21:1: key 'inlet': an [inlet] section but no face is a velocity_inlet. Valid: set one face in [boundaries] to "velocity_inlet"

</system-out>
	</testcase>
	<testcase name="app.missing_section" classname="app.missing_section" time="0.131276" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/missing_section.toml: missing section [fluid] (density and kinematic_viscosity or dynamic_viscosity)

</system-out>
	</testcase>
	<testcase name="app.missing_run" classname="app.missing_run" time="0.126439" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/missing_run.toml: missing section [run] (end_time or steps)

</system-out>
	</testcase>
	<testcase name="app.missing_file" classname="app.missing_file" time="0.0793069" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/no_such_case.toml: cannot open the case file for reading

</system-out>
	</testcase>
	<testcase name="app.unwritable_output" classname="app.unwritable_output" time="0.125555" status="run">
		<system-out>case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
cloglb: error: output directory '/proc/cloglb-out' cannot be created: No such file or directory; choose another with --out DIR or output.directory

</system-out>
	</testcase>
	<testcase name="app.set_override" classname="app.set_override" time="0.126773" status="run">
		<system-out>cloglb: error: --set lbm.tau=0.45: lbm.tau: tau = 0.45 &lt;= 0.5 gives a zero or negative lattice viscosity; valid: tau &gt; 0.5 (0.55 .. 2 is the accurate range)

</system-out>
	</testcase>
	<testcase name="app.set_unknown_key" classname="app.set_unknown_key" time="0.122167" status="run">
		<system-out>cloglb: error: --set lbm.tua=0.9: key 'lbm.tua': unknown key (did you mean 'tau'?). Valid: keys in [lbm]: collision, dt, magic, precision, tau

</system-out>
	</testcase>
	<testcase name="app.usage" classname="app.usage" time="0.0727088" status="run">
		<system-out>cloglb: error: unknown command 'frobnicate'; valid: run, check, dlvo, bench (see cloglb --help)

</system-out>
	</testcase>
	<testcase name="app.runaway_velocity_stops" classname="app.runaway_velocity_stops" time="0.135484" status="run">
		<system-out>case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
running on 1 thread(s), output in /work/main/build/single/tests/app/out-unstable
  memory fluid                 185 B/cell                -      0.12 MB  (populations 152, flags 1, moments 32)
cloglb: error: the run went unstable: lattice speed 0.000630 (Mach 0.001091) in cell (3, 10...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.restart_missing_file" classname="app.restart_missing_file" time="0.130272" status="run">
		<system-out>case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
running on 1 thread(s), output in /work/main/build/single/tests/app/out-restart
  memory fluid                 185 B/cell                -      0.12 MB  (populations 152, flags 1, moments 32)
cloglb: error: /work/main/build/single/tests/app/no_such.h5: no such checkpoint file

</system-out>
	</testcase>
	<testcase name="app.restart_not_a_checkpoint" classname="app.restart_not_a_checkpoint" time="0.133372" status="run">
		<system-out>case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
running on 1 thread(s), output in /work/main/build/single/tests/app/out-restart2
  memory fluid                 185 B/cell                -      0.12 MB  (populations 152, flags 1, moments 32)
cloglb: error: /work/main/tests/app/good.toml: not an HDF5 file (or a damaged one)

</system-out>
	</testcase>
	<testcase name="app.device_with_cells" classname="app.device_with_cells" time="0.127351" status="run">
		<system-out>cloglb: error: --set domain.cells=[10,10,10]: key 'domain.cells': the [device] sets the grid from its dimensions. Valid: remove domain.cells

</system-out>
	</testcase>
	<testcase name="app.device_not_multiple_of_dx" classname="app.device_not_multiple_of_dx" time="0.127272" status="run">
		<system-out>cloglb: error: /work/main/cases/connected-flow.toml:20:14: key 'device.pore_width': length 0.000020 m is 6.666667 cells. Valid: a whole number of cells of domain.dx = 3e-06 m, e.g. 1.8e-05 m or 2.1e-05 m

</system-out>
	</testcase>
	<testcase name="app.vtk_field_unknown" classname="app.vtk_field_unknown" time="0.123108" status="run">
		<system-out>cloglb: error: --set output.vtk_fields=["vorticity"]: key 'output.vtk_fields': "vorticity" is not an option. Valid: an array of distinct entries from "velocity", "pressure", "flags"

</system-out>
	</testcase>
	<testcase name="app.checkpoint_for_restart" classname="app.checkpoint_for_restart" time="0.0962701" status="run">
		<system-out>case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               20 (2e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
running on 1 thread(s), output in /work/main/build/single/tests/app/out-cp
  memory fluid                 185 B/cell                -      0.12 MB  (populations 152, flags 1, moments 32)
step 20/20 (100%)  t = 2e-06 s  0.48 MLUPS  ETA 0 s
done: 20 steps in 0 s, 0.4 MLUPS; data in /wo...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.restart_continues" classname="app.restart_continues" time="0.128738" status="run">
		<system-out>step                     50 1
time_s                   5e-06 s
mean_ux_m_s              1.62495e-21 m/s
mean_uy_m_s              -0.00616852 m/s
mean_uz_m_s              0 m/s
max_speed_m_s            0.0101744 m/s
mass_change              0.000321902 1
pressure_drop_Pa         18.9665 Pa
outlet_flux_m3_s         1.66968e-13 m^3/s
case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -   ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.dem_runs" classname="app.dem_runs" time="1.20292" status="run">
		<system-out>case dem-collisions (/work/main/cases/dem-collisions.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              1e-08 s = 0.04262 Rayleigh time (2.346e-07 s)
  Hertz time          9.053e-07 s at 0.05385 m/s (dt = 0.01105 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
running on 1 thread(s), output in /work/main/build/single/tests/app/out-dem
step 40000/40000 (100%)  t = 0.0004 s  0.15 M particle-steps/s  ETA 0 s
done: 40000 DEM steps in 1 s; data in /work/main/build/single/tests/app/out-dem (particles.pvd, trajectories.csv, run.h5, diagnostics.csv)

</system-out>
	</testcase>
	<testcase name="app.dem_overlap" classname="app.dem_overlap" time="0.137721" status="run">
		<system-out>case dem-collisions (/work/main/tests/app/bad_cases/dem_overlap.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              1e-08 s = 0.04262 Rayleigh time (2.346e-07 s)
  Hertz time          9.053e-07 s at 0.05385 m/s (dt = 0.01105 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
  [error] particles 0 and 1 overlap by 2e-06 m at the start; valid: centres at least 2 r = 5e-06 m apart
check: FAILED (errors above)

</system-out>
	</testcase>
	<testcase name="app.dem_inside_pillar" classname="app.dem_inside_pillar" time="0.123948" status="run">
		<system-out>case dem-inside-pillar (/work/main/tests/app/bad_cases/dem_inside_pillar.toml)
  grid                70 x 130 x 10 = 91000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           2 of radius 2.5e-06 m
  dem dt              1e-08 s = 0.04262 Rayleigh time (2.346e-07 s)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
  [error] particle 0 at (3e-05, 0.00021, 1e-05) m is inside a wall or pillar (nearest surface point (3e-05, 0.0002, 1e-05) m); valid: at least r = 2.5e-06 m from every wall
check: FAILED (errors above)

</system-out>
	</testcase>
	<testcase name="app.dem_negative_radius" classname="app.dem_negative_radius" time="0.123536" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/dem_negative_radius.toml:23:10: key 'particles.radius': value -2.5e-06 (SI) is out of range. Valid: (0, 0.1] in SI units

</system-out>
	</testcase>
	<testcase name="app.dlvo_range_inside_the_wells" classname="app.dlvo_range_inside_the_wells" time="0.126109" status="run">
		<system-out>case dem-collisions (/work/main/tests/app/bad_cases/dem_dt_too_large.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              1e-07 s = 0.4262 Rayleigh time (2.346e-07 s)
  Hertz time          9.053e-07 s at 0.05385 m/s (dt = 0.1105 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 2.5 -&gt; 5 nm (sphere-wall), 2.5 -&gt; 5 nm (sphere-sphere), from dem.dlvo.range
  [error] /work/main/tests/app/bad_cases/dem_dt_too_large.toml: dem.dt = 1e-07 s is 0.4262 of the Rayleigh time 2.346e-07 s; valid: at most 0.3 of it (0.1 is common practice), or set dem.allow_large_dt = true
  [error] --set dem.dlvo.range="5 nm": dem.dlvo.range = 5e-09 m would switch DLVO off from 2.5e-09 m, inside its barrier and secondary minimum; valid: at least 2e-08 m, or leave it out to derive it
  [warning] dem.dt is 0.1105 o...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.dem_dt_too_large" classname="app.dem_dt_too_large" time="0.124366" status="run">
		<system-out>case dem-collisions (/work/main/tests/app/bad_cases/dem_dt_too_large.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              1e-07 s = 0.4262 Rayleigh time (2.346e-07 s)
  Hertz time          9.053e-07 s at 0.05385 m/s (dt = 0.1105 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
  [error] /work/main/tests/app/bad_cases/dem_dt_too_large.toml: dem.dt = 1e-07 s is 0.4262 of the Rayleigh time 2.346e-07 s; valid: at most 0.3 of it (0.1 is common practice), or set dem.allow_large_dt = true
  [warning] dem.dt is 0.1105 of the Hertz contact time 9.053e-07 s at 0.05385 m/s: a collision spans fewer than 10 steps
check: FAILED (errors above)

</system-out>
	</testcase>
	<testcase name="app.dem_dt_half_the_limit" classname="app.dem_dt_half_the_limit" time="0.124504" status="run">
		<system-out>case dem-collisions (/work/main/tests/app/bad_cases/dem_dt_too_large.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              3.519e-08 s = 0.15 Rayleigh time (2.346e-07 s)
  Hertz time          9.053e-07 s at 0.05385 m/s (dt = 0.03887 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
  [info] dem.dt = 3.519e-08 s is 0.15 of the Rayleigh time 2.346e-07 s (0.1-0.3 is the usual range)
check: ok

</system-out>
	</testcase>
	<testcase name="app.dem_dt_twice_the_limit" classname="app.dem_dt_twice_the_limit" time="0.125187" status="run">
		<system-out>case dem-collisions (/work/main/tests/app/bad_cases/dem_dt_too_large.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              1.408e-07 s = 0.6 Rayleigh time (2.346e-07 s)
  Hertz time          9.053e-07 s at 0.05385 m/s (dt = 0.1555 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
  [error] --set dem.dt="140.8 ns": dem.dt = 1.408e-07 s is 0.6 of the Rayleigh time 2.346e-07 s; valid: at most 0.3 of it (0.1 is common practice), or set dem.allow_large_dt = true
  [warning] dem.dt is 0.1555 of the Hertz contact time 9.053e-07 s at 0.05385 m/s: a collision spans fewer than 10 steps
check: FAILED (errors above)

</system-out>
	</testcase>
	<testcase name="app.dem_dt_allowed" classname="app.dem_dt_allowed" time="0.126554" status="run">
		<system-out>case dem-collisions (/work/main/tests/app/bad_cases/dem_dt_too_large.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              1e-07 s = 0.4262 Rayleigh time (2.346e-07 s)
  Hertz time          9.053e-07 s at 0.05385 m/s (dt = 0.1105 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
  [warning] dem.dt = 1e-07 s is 0.4262 of the Rayleigh time 2.346e-07 s (above 0.3, allowed by dem.allow_large_dt)
  [warning] dem.dt is 0.1105 of the Hertz contact time 9.053e-07 s at 0.05385 m/s: a collision spans fewer than 10 steps
check: ok

</system-out>
	</testcase>
	<testcase name="app.dem_zeta_in_volts" classname="app.dem_zeta_in_volts" time="0.124302" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/dem_zeta_in_volts.toml:30:18: key 'particles.zeta_potential': value -37 (SI) is out of range. Valid: [-0.2, 0.2] in SI units

</system-out>
	</testcase>
	<testcase name="app.dem_velocity_count" classname="app.dem_velocity_count" time="0.123658" status="run">
		<system-out>cloglb: error: /work/main/tests/app/bad_cases/dem_velocity_count.toml:33:14: key 'particles.velocities': 3 velocities for 4 positions. Valid: one velocity per position

</system-out>
	</testcase>
	<testcase name="app.coupled_runs" classname="app.coupled_runs" time="0.892837" status="run">
		<system-out>step                     61 1
time_s                   0.10004 s
mean_ux_m_s              -1.65147e-10 m/s
mean_uy_m_s              -1.95783e-09 m/s
mean_uz_m_s              -0.000103521 m/s
max_speed_m_s            0.0316378 m/s
mass_change              -2.11275e-13 1
particles                1 1
mean_particle_speed_m_s  0.0283655 m/s
max_particle_speed_m_s   0.0283655 m/s
contacts                 0 1
particles_inserted       0 1
particles_removed        0 1
case settling-demo (/work/main/cases/settling-demo.toml)
  grid                53 x 53 x 85 = 238765 cells
  dx                  0.001875 m
  collision           trt, magic 0.1875, single
  tau                 0.807447
  nu                  0.0002197 m^2/s
  nu (lattice)        0.1025
  dt                  0.00164 s
  velocity            0 m/s (none)
  lattice velocity    0 dx/dt
  lattice Mach        0
  Reynolds            0 (length 0.09937 m)
  steps               61 (0.1 s simulated)
  particles           1 of radius 0.0075 m
  dem dt              9....
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.coupled_check_prints_resolution" classname="app.coupled_check_prints_resolution" time="0.124574" status="run">
		<system-out>case settling-demo (/work/main/cases/settling-demo.toml)
  grid                53 x 53 x 85 = 238765 cells
  dx                  0.001875 m
  collision           trt, magic 0.1875, single
  tau                 0.807447
  nu                  0.0002197 m^2/s
  nu (lattice)        0.1025
  dt                  0.00164 s
  velocity            0 m/s (none)
  lattice velocity    0 dx/dt
  lattice Mach        0
  Reynolds            0 (length 0.09937 m)
  steps               976 (1.601 s simulated)
  particles           1 of radius 0.0075 m
  dem dt              9.647e-05 s = 0.1295 Rayleigh time (0.000745 s)
  DEM substeps        17 per fluid step
  forcing             solved to a marker slip of 0.001 of the unforced one, tangential Navier slip length 0.035 cells (conjugate gradients, warm-started)
  lubrication         below 2.419e+06 nm; normal smooth (the law less the law at h + h_c (1 - h/h_d)^2, h_c = 5.419e+05 nm, h_d = 2.419e+06 nm), tangential smooth (the law less the law at h + h_c (1 - h/h_d)^2, h_c = 3.26...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.coupled_too_coarse" classname="app.coupled_too_coarse" time="0.119892" status="run">
		<system-out>case settling-demo (/work/main/cases/settling-demo.toml)
  grid                53 x 53 x 85 = 238765 cells
  dx                  0.001875 m
  collision           trt, magic 0.1875, single
  tau                 0.807447
  nu                  0.0002197 m^2/s
  nu (lattice)        0.1025
  dt                  0.00164 s
  velocity            0 m/s (none)
  lattice velocity    0 dx/dt
  lattice Mach        0
  Reynolds            0 (length 0.09937 m)
  steps               976 (1.601 s simulated)
  particles           1 of radius 0.003 m
  dem dt              9.647e-05 s = 0.3237 Rayleigh time (0.000298 s)
  DEM substeps        17 per fluid step
  forcing             solved to a marker slip of 0.001 of the unforced one, tangential Navier slip length 0.035 cells (conjugate gradients, warm-started)
  lubrication         below 2.419e+06 nm; normal smooth (the law less the law at h + h_c (1 - h/h_d)^2, h_c = 5.419e+05 nm, h_d = 2.419e+06 nm), tangential smooth (the law less the law at h + h_c (1 - h/h_d)^2, h_c = 3.262...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.coupling_unknown_key" classname="app.coupling_unknown_key" time="0.124542" status="run">
		<system-out>cloglb: error: --set coupling.kernal="roma3": key 'coupling.kernal': unknown key (did you mean 'kernel'?). Valid: keys in [coupling]: forcing_iterations, forcing_tolerance, kernel, lubrication, lubrication_cutoff, lubrication_departure, lubrication_tangential_cutoff, lubrication_tangential_departure, method

</system-out>
	</testcase>
	<testcase name="app.unresolved_runs" classname="app.unresolved_runs" time="0.70605" status="run">
		<system-out>step                     120 1
time_s                   0.002 s
mean_ux_m_s              -1.4502e-10 m/s
mean_uy_m_s              -4.4308e-10 m/s
mean_uz_m_s              6.68472e-08 m/s
max_speed_m_s            4.59891e-06 m/s
mass_change              1.9762e-14 1
particles                20 1
mean_particle_speed_m_s  2.10234e-05 m/s
max_particle_speed_m_s   2.2418e-05 m/s
contacts                 0 1
particles_inserted       0 1
particles_removed        0 1
case sedimentation-unresolved-demo (/work/main/cases/sedimentation-unresolved-demo.toml)
  grid                40 x 40 x 40 = 64000 cells
  dx                  1e-05 m
  collision           trt, magic 0.1875, single
  tau                 1
  nu                  1e-06 m^2/s
  nu (lattice)        0.1667
  dt                  1.667e-05 s
  velocity            0 m/s (none)
  lattice velocity    0 dx/dt
  lattice Mach        0
  Reynolds            0 (length 0.0004 m)
  steps               120 (0.002 s simulated)
  particles           20 of radius 2.5e-06 m
 ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.unresolved_refuses_resolved_keys" classname="app.unresolved_refuses_resolved_keys" time="0.127502" status="run">
		<system-out>cloglb: error: --set coupling.retraction=0.4: key 'coupling.retraction': a key of the resolved method. Valid: for method = "unresolved": drag and smoothing

</system-out>
	</testcase>
	<testcase name="app.unresolved_hill_koch_ladd" classname="app.unresolved_hill_koch_ladd" time="0.121869" status="run">
		<system-out>case sedimentation-unresolved-demo (/work/main/cases/sedimentation-unresolved-demo.toml)
  grid                40 x 40 x 40 = 64000 cells
  dx                  1e-05 m
  collision           trt, magic 0.1875, single
  tau                 1
  nu                  1e-06 m^2/s
  nu (lattice)        0.1667
  dt                  1.667e-05 s
  velocity            0 m/s (none)
  lattice velocity    0 dx/dt
  lattice Mach        0
  Reynolds            0 (length 0.0004 m)
  steps               1200 (0.02 s simulated)
  particles           20 of radius 2.5e-06 m
  dem dt              9.98e-08 s = 0.269 Rayleigh time (3.71e-07 s)
  DEM substeps        167 per fluid step
  resolution          0.5 cells per particle diameter
  settling speed      2.044e-05 m/s (Stokes' law, upper estimate)
  memory              16.16 MB (estimated, for at most 20 particles)
  memory fluid                 209 B/cell                -     15.48 MB  (single populations, flags, moments, force field)
  memory unresolved coupling     8 B/cell  3...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.unresolved_drag_unknown" classname="app.unresolved_drag_unknown" time="0.126216" status="run">
		<system-out>cloglb: error: --set coupling.drag="ergun": key 'coupling.drag': "ergun" is not an option. Valid: one of "koch_hill", "hill_koch_ladd", "beetstra"

</system-out>
	</testcase>
	<testcase name="app.coupling_method_unknown" classname="app.coupling_method_unknown" time="0.127541" status="run">
		<system-out>cloglb: error: --set coupling.method="hybrid": key 'coupling.method': "hybrid" is not an option. Valid: one of "resolved", "unresolved"

</system-out>
	</testcase>
	<testcase name="app.coupling_without_fluid" classname="app.coupling_without_fluid" time="0.107951" status="run">
		<system-out>cloglb: error: /work/main/cases/dem-collisions.toml:0:0: key 'coupling': a [coupling] section without both [fluid] and [particles]. Valid: remove [coupling], or add the missing section

</system-out>
	</testcase>
	<testcase name="app.dlvo_profiles" classname="app.dlvo_profiles" time="0.719081" status="run">
		<system-out>DLVO of dem-collisions (r = 2.5e-06 m, 1/kappa = 0.962 nm, Z_pp = 1.1e-11 J/m, Z_pw = 7.011e-12 J/m)
  particle-particle: barrier 609.9 kT at 0.625 nm, secondary minimum -126.6 kT at 4.365 nm
  particle-wall:     barrier 96.1 kT at 0.905 nm, secondary minimum -292.9 kT at 3.515 nm
wrote /work/main/build/single/tests/app/out-dlvo/dlvo_profiles.csv, /work/main/build/single/tests/app/out-dlvo/dlvo_profiles.h5 and /work/main/build/single/tests/app/out-dlvo/dlvo_profiles.png

</system-out>
	</testcase>
	<testcase name="app.dlvo_needs_particles" classname="app.dlvo_needs_particles" time="0.124465" status="run">
		<system-out>cloglb: error: /work/main/tests/app/good.toml: no [particles] section: the DLVO profiles need particle and wall properties

</system-out>
	</testcase>
	<testcase name="app.feed_check_prints_rate" classname="app.feed_check_prints_rate" time="0.119266" status="run">
		<system-out>case connected-demo (/work/main/cases/connected-demo.toml)
  grid                60 x 72 x 24 = 103680 cells
  dx                  8.333e-07 m
  collision           trt, magic 0.1875, single
  tau                 2
  nu                  1e-06 m^2/s
  nu (lattice)        0.5
  dt                  3.472e-07 s
  velocity            0.01013 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.004219 dx/dt
  lattice Mach        0.007307
  Reynolds            0.2025 (length 2e-05 m)
  density variation   0.4219 % (estimated)
  steps               14400 (0.005 s simulated)
  particles           0 of radius 2.5e-06 m
  dem dt              2.894e-08 s = 0.1233 Rayleigh time (2.346e-07 s)
  Hertz time          1.265e-06 s at 0.01013 m/s (dt = 0.02288 of it)
  DEM substeps        12 per fluid step
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 121.4 -&gt; 242.9 nm (sphere-wall), 85.04 -&gt; 170.1 nm (sphere-sphere)...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.feed_fraction_too_high" classname="app.feed_fraction_too_high" time="0.120102" status="run">
		<system-out>cloglb: error: --set feed.volume_fraction=0.5: key 'feed.volume_fraction': value 0.5 (SI) is out of range. Valid: (0, 0.4] in SI units

</system-out>
	</testcase>
	<testcase name="app.feed_without_particles" classname="app.feed_without_particles" time="0.126645" status="run">
		<system-out>cloglb: error: /work/main/cases/connected-flow.toml:0:0: key 'feed': a [feed] section in a case without both [fluid] and [particles]. Valid: remove [feed], or add the missing section

</system-out>
	</testcase>
	<testcase name="app.feed_without_inlet" classname="app.feed_without_inlet" time="0.123708" status="run">
		<system-out>cloglb: error: /work/main/cases/settling-demo.toml:0:0: key 'feed': a [feed] section but no face is a velocity_inlet. Valid: a velocity_inlet face ([boundaries] or a [device]) for the feed to enter through

</system-out>
	</testcase>
	<testcase name="app.analysis_unknown_key" classname="app.analysis_unknown_key" time="0.123425" status="run">
		<system-out>cloglb: error: --set analysis.deposit_sped="1 mm/s": key 'analysis.deposit_sped': unknown key (did you mean 'deposit_speed'?). Valid: keys in [analysis]: clog_fraction, collision_gap, collision_window, deposit_speed, edge_distance, enabled, glide_distance, pressure_window, speed_window

</system-out>
	</testcase>
	<testcase name="app.analysis_without_particles" classname="app.analysis_without_particles" time="0.128084" status="run">
		<system-out>cloglb: error: /work/main/cases/connected-flow.toml:0:0: key 'analysis': an [analysis] section in a case without both [fluid] and [particles]. Valid: remove [analysis], or add the missing section

</system-out>
	</testcase>
	<testcase name="app.fouling_demo_runs" classname="app.fouling_demo_runs" time="3.4691" status="run">
		<system-out>step                     1440 1
time_s                   0.0005 s
mean_ux_m_s              9.36229e-07 m/s
mean_uy_m_s              -0.00504204 m/s
mean_uz_m_s              2.53217e-07 m/s
max_speed_m_s            0.0162512 m/s
mass_change              0.0127405 1
pressure_drop_Pa         49.5818 Pa
outlet_flux_m3_s         4.3986e-12 m^3/s
flux_row0_gap0_m3_s      1.37453e-12 m^3/s
flux_row0_gap1_m3_s      1.69169e-12 m^3/s
flux_row0_gap2_m3_s      1.36561e-12 m^3/s
flux_row1_gap0_m3_s      1.38495e-12 m^3/s
flux_row1_gap1_m3_s      1.63726e-12 m^3/s
flux_row1_gap2_m3_s      1.3807e-12 m^3/s
particles                13 1
mean_particle_speed_m_s  0.00602488 m/s
max_particle_speed_m_s   0.00945528 m/s
contacts                 0 1
particles_inserted       13 1
particles_removed        0 1
deposits_upstream        0 1
deposits_inner           0 1
deposits_downstream      0 1
clusters_of_two_or_more  0 1
events_wall_primary      0 1
events_collision_assisted 0 1
events_edge_adsorption   0 1
events_glide          ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.adhesion_step_is_usual" classname="app.adhesion_step_is_usual" time="0.124975" status="run">
		<system-out>case connected-demo (/work/main/cases/connected-demo.toml)
  grid                60 x 72 x 24 = 103680 cells
  dx                  8.333e-07 m
  collision           trt, magic 0.1875, single
  tau                 2
  nu                  1e-06 m^2/s
  nu (lattice)        0.5
  dt                  3.472e-07 s
  velocity            0.01013 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.004219 dx/dt
  lattice Mach        0.007307
  Reynolds            0.2025 (length 2e-05 m)
  density variation   0.4219 % (estimated)
  steps               14400 (0.005 s simulated)
  particles           0 of radius 2.5e-06 m
  dem dt              4.96e-08 s = 0.2114 Rayleigh time (2.346e-07 s)
  Hertz time          1.265e-06 s at 0.01013 m/s (dt = 0.03922 of it)
  DEM substeps        7 per fluid step
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 121.4 -&gt; 242.9 nm (sphere-wall), 85.04 -&gt; 170.1 nm (sphere-sphere), ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.check_prints_memory" classname="app.check_prints_memory" time="0.129811" status="fail">
		<failure message=""/>
		<system-out>case connected-demo (/work/main/cases/connected-demo.toml)
  grid                60 x 72 x 24 = 103680 cells
  dx                  8.333e-07 m
  collision           trt, magic 0.1875, single
  tau                 2
  nu                  1e-06 m^2/s
  nu (lattice)        0.5
  dt                  3.472e-07 s
  velocity            0.01013 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.004219 dx/dt
  lattice Mach        0.007307
  Reynolds            0.2025 (length 2e-05 m)
  density variation   0.4219 % (estimated)
  steps               14400 (0.005 s simulated)
  particles           0 of radius 2.5e-06 m
  dem dt              2.894e-08 s = 0.1233 Rayleigh time (2.346e-07 s)
  Hertz time          1.265e-06 s at 0.01013 m/s (dt = 0.02288 of it)
  DEM substeps        12 per fluid step
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 121.4 -&gt; 242.9 nm (sphere-wall), 85.04 -&gt; 170.1 nm (sphere-sphere), from where |F| &lt; 3.77e-13 N, 1% of the Stokes drag at the deposit speed
  forcing             solved to a marker slip of 0.001 of the unforced one, tangential Navier slip length 0.035 cells (conjugate gradients, warm-started)
  lubrication         below 1075 nm; normal smooth (the law less the law at h + h_c (1 - h/h_d)^2, h_c = 240.8 nm, h_d = 1075 nm), tangential smooth (the law less the law at h + h_c (1 - h/h_d)^2, h_c = 145 nm, h_d = 758.3 nm), least gap 0.4 nm (the DLVO contact gap)
  resolution          6 cells per particle diameter
  particles fed       2.75e+04 per s; in the domain 68.75 on average over the run (each about one transit, 0.01333 s, without deposits), at most 137.5
  memory              38.66 MB (estimated, for at most 137.5 particles)
  memory fluid                 209 B/cell                -     24.93 MB  (single populations, flags, moments, force field)
  memory immersed boundary       4 B/cell 95830 B/particle     13.65 MB  (scratch 4 B per cell; 85 markers x 720 B, 281 support cells x 104 B per particle, control volume, loads and drag reaction 5251 B per particle)
  memory DEM                            -   344 B/particle      0.07 MB  (particle columns 188, force buffers 48, lists 60, fluid loads 48; 65 B per neighbour pair)
  cost (one core, estimated; validation/speed_accuracy) for 69 particles (their mean in the domain over the run):
    rung                            cells  steps/ms  sub  markers   fluid s/ms  particle s/ms     total s/ms   drag err
    resolved, 4 cells/D         3.072e+04      1280   27       31        1.889         0.1124          9.614     -16.0%
  &gt; resolved, 6 cells/D         1.037e+05      2880   12       85        14.34         0.6629          59.92      -5.8%
    resolved, 8 cells/D         2.458e+05      5120    7      164        60.44           2.26          215.8      -2.5%
    unresolved, this grid       1.037e+05      2880   12        0        14.34        0.02441          16.02          -
    (s/ms: core-seconds per simulated millisecond; drag err: simple cubic array at c = 0.343 against Zick &amp; Homsy)
  [info] the DEM step 2.894e-08 s (the fluid step over 12 sub-steps, dem.dt = 3e-08 s) is 0.1233 of the Rayleigh time 2.346e-07 s (0.1-0.3 is the usual range)
  [info] particles span 6 cells per diameter (drag within 6% at 6; 8 or more keeps it within 0.2%)
  [info] the feed brings 2.75e+04 particles/s at a volume fraction of 0.4: about 137.5 over the run
  [warning] a feed above 20% by volume may not find room next to the inlet every step; particles that find none wait (none is lost)
check: ok

CMake Error at /work/main/tests/app/expect_exit.cmake:10 (message):
  output does not match 'memory fluid +361 B/cell.*memory immersed boundary
  +4 B/cell +[0-9]+ B/particle.*memory DEM'


</system-out>
	</testcase>
	<testcase name="app.check_prints_ladder" classname="app.check_prints_ladder" time="0.127231" status="run">
		<system-out>case connected-demo (/work/main/cases/connected-demo.toml)
  grid                60 x 72 x 24 = 103680 cells
  dx                  8.333e-07 m
  collision           trt, magic 0.1875, single
  tau                 2
  nu                  1e-06 m^2/s
  nu (lattice)        0.5
  dt                  3.472e-07 s
  velocity            0.01013 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.004219 dx/dt
  lattice Mach        0.007307
  Reynolds            0.2025 (length 2e-05 m)
  density variation   0.4219 % (estimated)
  steps               14400 (0.005 s simulated)
  particles           0 of radius 2.5e-06 m
  dem dt              2.894e-08 s = 0.1233 Rayleigh time (2.346e-07 s)
  Hertz time          1.265e-06 s at 0.01013 m/s (dt = 0.02288 of it)
  DEM substeps        12 per fluid step
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 121.4 -&gt; 242.9 nm (sphere-wall), 85.04 -&gt; 170.1 nm (sphere-sphere)...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.lubrication_off_warns" classname="app.lubrication_off_warns" time="0.122844" status="run">
		<system-out>case connected-demo (/work/main/cases/connected-demo.toml)
  grid                60 x 72 x 24 = 103680 cells
  dx                  8.333e-07 m
  collision           trt, magic 0.1875, single
  tau                 2
  nu                  1e-06 m^2/s
  nu (lattice)        0.5
  dt                  3.472e-07 s
  velocity            0.01013 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.004219 dx/dt
  lattice Mach        0.007307
  Reynolds            0.2025 (length 2e-05 m)
  density variation   0.4219 % (estimated)
  steps               14400 (0.005 s simulated)
  particles           0 of radius 2.5e-06 m
  dem dt              2.894e-08 s = 0.1233 Rayleigh time (2.346e-07 s)
  Hertz time          1.265e-06 s at 0.01013 m/s (dt = 0.02288 of it)
  DEM substeps        12 per fluid step
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 121.4 -&gt; 242.9 nm (sphere-wall), 85.04 -&gt; 170.1 nm (sphere-sphere)...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.dx_too_small_for_a_time_step" classname="app.dx_too_small_for_a_time_step" time="0.127051" status="run">
		<system-out>cloglb: error: --set domain.dx="1e-300 m": domain.dx = 1e-300 m, tau = 0.8 and nu = 1e-06 m^2/s give the time step 0 s, which a double cannot hold; valid: dx and tau that give a finite positive dt

</system-out>
	</testcase>
	<testcase name="app.dem_dt_too_many_substeps" classname="app.dem_dt_too_many_substeps" time="0.128047" status="run">
		<system-out>case connected-demo (/work/main/cases/connected-demo.toml)
  grid                60 x 72 x 24 = 103680 cells
  dx                  8.333e-07 m
  collision           trt, magic 0.1875, single
  tau                 2
  nu                  1e-06 m^2/s
  nu (lattice)        0.5
  dt                  3.472e-07 s
  velocity            0.01013 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.004219 dx/dt
  lattice Mach        0.007307
  Reynolds            0.2025 (length 2e-05 m)
  density variation   0.4219 % (estimated)
  steps               14400 (0.005 s simulated)
  particles           0 of radius 2.5e-06 m
  dem dt              3.158e-19 s = 1.346e-12 Rayleigh time (2.346e-07 s)
  Hertz time          1.265e-06 s at 0.01013 m/s (dt = 2.497e-13 of it)
  DEM substeps        1.1e+12 per fluid step
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 121.4 -&gt; 242.9 nm (sphere-wall), 85.04 -&gt; 170.1 nm (sphe...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.bench_size_not_a_number" classname="app.bench_size_not_a_number" time="0.084567" status="run">
		<system-out>cloglb: error: --size: Value x not in range 4 to 1024 (see cloglb bench --help)

</system-out>
	</testcase>
	<testcase name="app.run_help" classname="app.run_help" time="0.0801916" status="run">
		<system-out>run a case, or continue one from a checkpoint
Usage: cloglb run [OPTIONS] CASE

Positionals:
  CASE TEXT REQUIRED          the case file (TOML, SI units)

Options:
  -h,--help                   Print this help message and exit
  --set TEXT                  override a key of the case: key=value (repeatable)
  --out TEXT                  output directory (default: the case's output.directory)
  --threads INT:INT in [1 - 4096]
                              OpenMP threads
  --restart TEXT              continue from this checkpoint.h5

exit codes: 0 ok, 1 internal error, 2 bad command line, 3 bad case file, 4 numerically unsafe case, 5 file could not be read or written or the output folder is in use, 6 the run went unstable, 7 stopped by SIGINT/SIGTERM (data files and checkpoint written)


</system-out>
	</testcase>
	<testcase name="app.no_command" classname="app.no_command" time="0.0710085" status="run">
		<system-out>cloglb: colloidal membrane fouling with resolved particles (D3Q19 lattice Boltzmann, immersed-boundary spheres, DEM with DLVO)
Usage: cloglb [OPTIONS] SUBCOMMAND

Options:
  -h,--help                   Print this help message and exit

Subcommands:
  run                         run a case, or continue one from a checkpoint
  check                       print the derived numbers, memory and cost; judge safety
  dlvo                        DLVO energy and force profiles: CSV, HDF5, PNG
  bench                       speed benchmarks

exit codes: 0 ok, 1 internal error, 2 bad command line, 3 bad case file, 4 numerically unsafe case, 5 file could not be read or written or the output folder is in use, 6 the run went unstable, 7 stopped by SIGINT/SIGTERM (data files and checkpoint written)


</system-out>
	</testcase>
	<testcase name="app.installed_dlvo_draws_its_figure" classname="app.installed_dlvo_draws_its_figure" time="0.725903" status="run">
		<system-out>DLVO of dem-collisions (r = 2.5e-06 m, 1/kappa = 0.962 nm, Z_pp = 1.1e-11 J/m, Z_pw = 7.011e-12 J/m)
  particle-particle: barrier 614.3 kT at 0.625 nm, secondary minimum -123.2 kT at 4.370 nm
  particle-wall:     barrier 100.7 kT at 0.905 nm, secondary minimum -289.1 kT at 3.515 nm
wrote /work/main/build/single/tests/app/out-installed-dlvo/dlvo_profiles.csv, /work/main/build/single/tests/app/out-installed-dlvo/dlvo_profiles.h5 and /work/main/build/single/tests/app/out-installed-dlvo/dlvo_profiles.png

</system-out>
	</testcase>
	<testcase name="app.outlet_pressure_too_high" classname="app.outlet_pressure_too_high" time="0.122282" status="run">
		<system-out>case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
  [error] --set outlet.pressure="1e9 Pa": outlet.pressure = 1e+09 Pa is a lattice density deviation of 3e+04 at the outlet; valid: |outlet.pressure| &lt;= 3333 Pa (deviation 0.1); 0 is the natural choice
check: FAILED (errors above)

</system-out>
	</testcase>
	<testcase name="app.end_time_too_many_steps" classname="app.end_time_too_many_steps" time="0.132867" status="run">
		<system-out>cloglb: error: --set run.end_time="1e300 s": run.end_time = 1e+300 s is 3.75e+306 fluid steps of 2.667e-07 s; valid: from one step to 1125899906842624 steps (2.667e-07 s to 3.002e+08 s), or run.steps

</system-out>
	</testcase>
	<testcase name="app.end_time_below_one_step" classname="app.end_time_below_one_step" time="0.127396" status="run">
		<system-out>cloglb: error: --set run.end_time="1e-30 s": run.end_time = 1e-30 s is 3.75e-24 fluid steps of 2.667e-07 s; valid: from one step to 1125899906842624 steps (2.667e-07 s to 3.002e+08 s), or run.steps

</system-out>
	</testcase>
	<testcase name="app.dem_end_time_too_many_steps" classname="app.dem_end_time_too_many_steps" time="0.126379" status="run">
		<system-out>cloglb: error: /work/main/cases/dem-collisions.toml: run.end_time = 0.0004 s is 4e+296 DEM steps of dem.dt = 1e-300 s; valid: from one step to 1125899906842624 steps (1e-300 s to 1.126e-285 s), or run.steps

</system-out>
	</testcase>
	<testcase name="app.dem_dt_far_too_many_substeps" classname="app.dem_dt_far_too_many_substeps" time="0.135933" status="run">
		<system-out>case connected-demo (/work/main/cases/connected-demo.toml)
  grid                60 x 72 x 24 = 103680 cells
  dx                  8.333e-07 m
  collision           trt, magic 0.1875, single
  tau                 2
  nu                  1e-06 m^2/s
  nu (lattice)        0.5
  dt                  3.472e-07 s
  velocity            0.01013 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.004219 dx/dt
  lattice Mach        0.007307
  Reynolds            0.2025 (length 2e-05 m)
  density variation   0.4219 % (estimated)
  steps               14400 (0.005 s simulated)
  particles           0 of radius 2.5e-06 m
  dem dt              3.158e-19 s = 1.346e-12 Rayleigh time (2.346e-07 s)
  Hertz time          1.265e-06 s at 0.01013 m/s (dt = 2.497e-13 of it)
  DEM substeps        1.1e+12 per fluid step
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 121.4 -&gt; 242.9 nm (sphere-wall), 85.04 -&gt; 170.1 nm (sphe...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.case_file_from_a_device" classname="app.case_file_from_a_device" time="0.140244" status="run">
		<system-out>cloglb: error: /dev/zero: the case file is larger than 16 MiB; valid: a TOML text of a few kB (particle positions go into particles.file, a CSV)

</system-out>
	</testcase>
	<testcase name="app.resolved_too_coarse" classname="app.resolved_too_coarse" time="0.125625" status="run">
		<system-out>cloglb: error: --set domain.dx="2.5 um": particles of radius 2.5e-06 m span 2 cells per diameter at domain.dx = 2.5e-06 m: too coarse to resolve (the marker sphere, retracted 0.676 cells, must exceed half a cell); valid: domain.dx below about 2.13e-06 m (6 or more cells per diameter for drag within 6%), or coupling.method = "unresolved"

</system-out>
	</testcase>
	<testcase name="app.bench_lbm_larger_than_memory" classname="app.bench_lbm_larger_than_memory" time="0.0852964" status="run">
		<system-out>cloglb: error: bench lbm --size 1024 needs about 364 GB, this machine has 25 GB; valid: --size up to 389

</system-out>
	</testcase>
	<testcase name="app.reference_velocity_below_the_inlet" classname="app.reference_velocity_below_the_inlet" time="0.128356" status="run">
		<system-out>case good (/work/main/tests/app/bad_cases/mach_too_high.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            3 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.3 dx/dt
  lattice Mach        0.5196
  Reynolds            18 (length 6e-06 m)
  density variation   24 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
  [error] lattice Mach 0.5196 (u = 0.3 dx/dt from inlet.mean_velocity (peak of the profile)) &gt; 0.3: compressibility errors dominate; valid: Mach &lt;= 0.3 (&lt;= 0.1 for accuracy) — lower lbm.dt or tau, or refine dx
  [warning] the estimated pressure drop 8000 Pa makes the lattice density...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.safety_lock_and_sigterm" classname="app.safety_lock_and_sigterm" time="2.01694" status="run">
		<system-out>$ cloglb run /work/main/tests/app/good.toml --out /work/main/build/single/tests/app/out-lock --set run.steps=10
-&gt; exit 5
case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               10 (1e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
cloglb: error: the output folder '/work/main/build/single/tests/app/out-lock' is in use by another cloglb run (process 3200 on vm, started 2026-12-18 17:03:41 UTC...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.safety_sigint_pure_dem" classname="app.safety_sigint_pure_dem" time="1.69743" status="run">
		<system-out>case dem-collisions (/work/main/cases/dem-collisions.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              1e-08 s = 0.04262 Rayleigh time (2.346e-07 s)
  Hertz time          9.053e-07 s at 0.05385 m/s (dt = 0.01105 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
running on 1 thread(s), output in /work/main/build/single/tests/app/out-sigint
stopped: 42016 DEM steps in 2 s; data in /work/main/build/single/tests/app/out-sigint (particles.pvd, trajectories.csv, run.h5, diagnostics.csv)
cloglb: stopped by SIGINT at step 42016 of 100000000 (pure-DEM runs have no checkpoints yet)

ok: SIGINT stops a pure-DEM run with exit 7 (got 7)
ok: ... saying so
ok: trajectories.csv holds the 1688 rows recorded
ok: diagn...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.safety_disk_full" classname="app.safety_disk_full" time="0.218723" status="run">
		<system-out>$ cloglb run /work/main/tests/app/good.toml --out /work/main/build/single/tests/app/out-full --set domain.cells=[30,60,20] --set run.steps=20 --set output.vtk_interval="1 us"
-&gt; exit 5

  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.2025 (length 3e-05 m)
  density variation   0.0108 % (estimated)
  steps               20 (2e-06 s simulated)
  memory              8.075 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      8.07 MB  (single populations, flags, moments)
running on 1 thread(s), output in /work/main/build/single/tests/app/out-full
  memory fluid                 185 B/cell                -      8.07 MB  (populations 152, flags 1, moments 3...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.safety_corrupt_checkpoint" classname="app.safety_corrupt_checkpoint" time="0.282231" status="run">
		<system-out>$ cloglb run /work/main/tests/app/good.toml --out /work/main/build/single/tests/app/out-corrupt --set run.steps=20 --set output.checkpoint_interval=1
-&gt; exit 0
case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               20 (2e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
running on 1 thread(s), output in /work/main/build/single/tests/app/out-corrupt
  memory fluid                 185 B/cell   ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.safety_restart_message" classname="app.safety_restart_message" time="0.268823" status="run">
		<system-out>$ cloglb run /work/main/tests/app/good.toml --out /work/main/build/single/tests/app/out-first --set run.steps=20 --set output.checkpoint_interval=1
-&gt; exit 0
case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               20 (2e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -      0.12 MB  (single populations, flags, moments)
running on 1 thread(s), output in /work/main/build/single/tests/app/out-first
  memory fluid                 185 B/cell       ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.safety_sigkill_keeps_flushed" classname="app.safety_sigkill_keeps_flushed" time="2.66012" status="run">
		<system-out>ok: a killed run keeps the 805 diagnostics rows flushed before the kill
ok: ... and run.h5
all passed
</system-out>
	</testcase>
	<testcase name="app.closing_line_without_files" classname="app.closing_line_without_files" time="0.133413" status="run">
		<system-out>step                     50 1
time_s                   5e-06 s
mean_ux_m_s              1.62495e-21 m/s
mean_uy_m_s              -0.00616852 m/s
mean_uz_m_s              0 m/s
max_speed_m_s            0.0101744 m/s
mass_change              0.000321902 1
pressure_drop_Pa         18.9665 Pa
outlet_flux_m3_s         1.66968e-13 m^3/s
case good (/work/main/tests/app/good.toml)
  grid                6 x 12 x 4 = 288 cells
  dx                  1e-06 m
  collision           trt, magic 0.1875, single
  tau                 0.8
  nu                  1e-06 m^2/s
  nu (lattice)        0.1
  dt                  1e-07 s
  velocity            0.00675 m/s (inlet.mean_velocity (peak of the profile))
  lattice velocity    0.000675 dx/dt
  lattice Mach        0.001169
  Reynolds            0.0405 (length 6e-06 m)
  density variation   0.054 % (estimated)
  steps               50 (5e-06 s simulated)
  memory              0.1243 MB (estimated, for at most 0 particles)
  memory fluid                 185 B/cell                -   ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="app.set_array_element" classname="app.set_array_element" time="0.121398" status="run">
		<system-out>case dem-collisions (/work/main/cases/dem-collisions.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              1e-08 s = 0.04262 Rayleigh time (2.346e-07 s)
  Hertz time          9.053e-07 s at 0.05385 m/s (dt = 0.01105 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
  [error] particle 0 at (1, 1, 1) m is outside the domain [0, 4e-05] x [0, 4e-05] x [0, 4e-05] m
  [error] particle 0 at (1, 1, 1) m is inside a wall or pillar (nearest surface point (4e-05, 1, 1) m); valid: at least r = 2.5e-06 m from every wall
check: FAILED (errors above)

</system-out>
	</testcase>
	<testcase name="app.quoted_dotted_key" classname="app.quoted_dotted_key" time="0.124295" status="run">
		<system-out>cloglb: error: --set "lbm.magic"=5: '"lbm' is not a section name; valid: section.key=value or section.key[i]=value (an element of an array)

</system-out>
	</testcase>
	<testcase name="app.dem_travel_per_step" classname="app.dem_travel_per_step" time="0.123454" status="run">
		<system-out>case dem-collisions (/work/main/cases/dem-collisions.toml)
  grid                20 x 20 x 20 = 8000 cells
  dx                  2e-06 m
  fluid               off (DEM only)
  particles           4 of radius 2.5e-06 m
  dem dt              1e-08 s = 0.04262 Rayleigh time (2.346e-07 s)
  Hertz time          2.308e-07 s at 50 m/s (dt = 0.04333 of it)
  DLVO                van der Waals hamaker (unretarded), double layer linear_superposition
  DLVO range          switched off smoothly over 125 -&gt; 250 nm (sphere-wall), 125 -&gt; 250 nm (sphere-sphere), from dem.dlvo.range
  [error] /work/main/cases/dem-collisions.toml: a particle at 50 m/s (the fastest initial or flow speed) moves 5e-07 m per DEM step, 0.2 of its radius; valid: at most 0.1 of it (dem.dt &lt;= 5e-09 s)
check: FAILED (errors above)

</system-out>
	</testcase>
	<testcase name="Switches.FluidOnlyCaseHoldsNoParticleCouplingOrForceState" classname="Switches.FluidOnlyCaseHoldsNoParticleCouplingOrForceState" time="0.0849673" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Switches.FluidOnlyCaseHoldsNoParticleCouplingOrForceState
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Switches
[ RUN      ] Switches.FluidOnlyCaseHoldsNoParticleCouplingOrForceState
/work/main/tests/sim/test_switches.cpp:48: Failure
Expected equality of these values:
  b.sim-&gt;fluid().memory_use().per_cell
    Which is: 185
  337.0
    Which is: 337
/work/main/tests/sim/test_switches.cpp:49: Failure
Expected equality of these values:
  sim::estimated_fluid_memory(b.c).per_cell
    Which is: 185
  337.0
    Which is: 337
[  FAILED  ] Switches.FluidOnlyCaseHoldsNoParticleCouplingOrForceState (43 ms)
[----------] 1 test from Switches (43 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (43 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] Switches.FluidOnlyCaseHoldsNoParticleCouplingOrForceState

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="Switches.SinglePrecisionHalvesThePopulations" classname="Switches.SinglePrecisionHalvesThePopulations" time="0.0868755" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Switches.SinglePrecisionHalvesThePopulations
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Switches
[ RUN      ] Switches.SinglePrecisionHalvesThePopulations
[       OK ] Switches.SinglePrecisionHalvesThePopulations (38 ms)
[----------] 1 test from Switches (38 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (39 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Switches.ResolvedCaseHoldsWhatCheckEstimates" classname="Switches.ResolvedCaseHoldsWhatCheckEstimates" time="0.166683" status="fail">
		<failure message=""/>
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Switches.ResolvedCaseHoldsWhatCheckEstimates
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Switches
[ RUN      ] Switches.ResolvedCaseHoldsWhatCheckEstimates
/work/main/tests/sim/test_switches.cpp:65: Failure
Expected equality of these values:
  b.sim-&gt;fluid().memory_use().per_cell
    Which is: 209
  361.0
    Which is: 361
/work/main/tests/sim/test_switches.cpp:66: Failure
Expected equality of these values:
  sim::estimated_fluid_memory(b.c).per_cell
    Which is: 209
  361.0
    Which is: 361
[  FAILED  ] Switches.ResolvedCaseHoldsWhatCheckEstimates (116 ms)
[----------] 1 test from Switches (116 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (117 ms total)
[  PASSED  ] 0 tests.
[  FAILED  ] 1 test, listed below:
[  FAILED  ] Switches.ResolvedCaseHoldsWhatCheckEstimates

 1 FAILED TEST
</system-out>
	</testcase>
	<testcase name="Switches.UnresolvedCaseHoldsNoImmersedBoundary" classname="Switches.UnresolvedCaseHoldsNoImmersedBoundary" time="0.103164" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Switches.UnresolvedCaseHoldsNoImmersedBoundary
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Switches
[ RUN      ] Switches.UnresolvedCaseHoldsNoImmersedBoundary
[       OK ] Switches.UnresolvedCaseHoldsNoImmersedBoundary (48 ms)
[----------] 1 test from Switches (48 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (49 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Switches.AnalysisOffOrDlvoOffBuildsNoEventDetector" classname="Switches.AnalysisOffOrDlvoOffBuildsNoEventDetector" time="0.178249" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Switches.AnalysisOffOrDlvoOffBuildsNoEventDetector
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Switches
[ RUN      ] Switches.AnalysisOffOrDlvoOffBuildsNoEventDetector
[       OK ] Switches.AnalysisOffOrDlvoOffBuildsNoEventDetector (125 ms)
[----------] 1 test from Switches (125 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (125 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Switches.EachDataFileIsASwitch" classname="Switches.EachDataFileIsASwitch" time="0.144491" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Switches.EachDataFileIsASwitch
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Switches
[ RUN      ] Switches.EachDataFileIsASwitch
step 5/5 (100%)  t = 5e-07 s  3.30 MLUPS  ETA 0 s
step 5/5 (100%)  t = 5e-07 s  5.48 MLUPS  ETA 0 s
step 5/5 (100%)  t = 5e-07 s  7.27 MLUPS  ETA 0 s
[       OK ] Switches.EachDataFileIsASwitch (92 ms)
[----------] 1 test from Switches (93 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (94 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="Switches.LubricationSwitchFollowsTheForcingAndRefusesAShrinkingGap" classname="Switches.LubricationSwitchFollowsTheForcingAndRefusesAShrinkingGap" time="0.138825" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = Switches.LubricationSwitchFollowsTheForcingAndRefusesAShrinkingGap
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Switches
[ RUN      ] Switches.LubricationSwitchFollowsTheForcingAndRefusesAShrinkingGap
[       OK ] Switches.LubricationSwitchFollowsTheForcingAndRefusesAShrinkingGap (87 ms)
[----------] 1 test from Switches (87 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (88 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="CostModel.NeighboursOfTheDemoScaleWithTheResolution" classname="CostModel.NeighboursOfTheDemoScaleWithTheResolution" time="0.0582852" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = CostModel.NeighboursOfTheDemoScaleWithTheResolution
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from CostModel
[ RUN      ] CostModel.NeighboursOfTheDemoScaleWithTheResolution
[       OK ] CostModel.NeighboursOfTheDemoScaleWithTheResolution (45 ms)
[----------] 1 test from CostModel (46 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (46 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="CostModel.ChargesTheParticlesInTheDomainOnAverage" classname="CostModel.ChargesTheParticlesInTheDomainOnAverage" time="0.0955891" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = CostModel.ChargesTheParticlesInTheDomainOnAverage
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from CostModel
[ RUN      ] CostModel.ChargesTheParticlesInTheDomainOnAverage
[       OK ] CostModel.ChargesTheParticlesInTheDomainOnAverage (84 ms)
[----------] 1 test from CostModel (84 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (84 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="CostModel.FluidOnlyCaseHasNoLadder" classname="CostModel.FluidOnlyCaseHasNoLadder" time="0.0580347" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = CostModel.FluidOnlyCaseHasNoLadder
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from CostModel
[ RUN      ] CostModel.FluidOnlyCaseHasNoLadder
[       OK ] CostModel.FluidOnlyCaseHasNoLadder (46 ms)
[----------] 1 test from CostModel (46 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (48 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="RunSafety.StopSignalEndsAtTheNextStepAndTheContinuationIsExact" classname="RunSafety.StopSignalEndsAtTheNextStepAndTheContinuationIsExact" time="0.149322" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = RunSafety.StopSignalEndsAtTheNextStepAndTheContinuationIsExact
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from RunSafety
[ RUN      ] RunSafety.StopSignalEndsAtTheNextStepAndTheContinuationIsExact
step 40/40 (100%)  t = 4e-06 s  1.38 MLUPS  ETA 0 s
step 27/27 (100%)  t = 2.7e-06 s  2.39 MLUPS  ETA 0 s
[       OK ] RunSafety.StopSignalEndsAtTheNextStepAndTheContinuationIsExact (96 ms)
[----------] 1 test from RunSafety (96 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (97 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="RunSafety.PureDemFlagsAParticleThatLeftTheBox" classname="RunSafety.PureDemFlagsAParticleThatLeftTheBox" time="0.1113" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = RunSafety.PureDemFlagsAParticleThatLeftTheBox
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from RunSafety
[ RUN      ] RunSafety.PureDemFlagsAParticleThatLeftTheBox
[       OK ] RunSafety.PureDemFlagsAParticleThatLeftTheBox (62 ms)
[----------] 1 test from RunSafety (62 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (64 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="RunSafety.PureDemChecksEveryParticleAtTheFirstOutput" classname="RunSafety.PureDemChecksEveryParticleAtTheFirstOutput" time="0.17332" status="run">
		<system-out>Running main() from ./googletest/src/gtest_main.cc
Note: Google Test filter = RunSafety.PureDemChecksEveryParticleAtTheFirstOutput
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from RunSafety
[ RUN      ] RunSafety.PureDemChecksEveryParticleAtTheFirstOutput
[       OK ] RunSafety.PureDemChecksEveryParticleAtTheFirstOutput (120 ms)
[----------] 1 test from RunSafety (120 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (120 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
	<testcase name="sim.cost_constants_match_the_study" classname="sim.cost_constants_match_the_study" time="1.53727" status="run">
		<system-out>kPerCell                     header 4.803e-08  fit 4.80333e-08  ok
kPerMarkerIteration          header 6.578e-07  fit 6.57781e-07  ok
kPerSubstep                  header 1.697e-07  fit 1.697e-07  ok
kPerStencilCell              header 1.006e-07  fit 1.0056e-07  ok
kSolvedForcingIterations     header 2.58  fit 2.58  ok
drag error 4 cells/D         header -0.0883  fit -0.0883103  ok
  (dense)                    header -0.1603  fit -0.160291  ok
drag error 6 cells/D         header 0.0053  fit 0.00527292  ok
  (dense)                    header -0.0579  fit -0.0579346  ok
drag error 8 cells/D         header 0.0017  fit 0.00166573  ok
  (dense)                    header -0.0255  fit -0.0255242  ok
drag error 12 cells/D        header -0.0003  fit -0.000268266  ok
  (dense)                    header -0.0039  fit -0.00388869  ok
drag error 16 cells/D        header -0.0011  fit -0.00110882  ok
  (dense)                    header 0.0004  fit 0.000418764  ok
cost constants: all agree with the fit
</system-out>
	</testcase>
	<testcase name="fuzz.case_reader_short" classname="fuzz.case_reader_short" time="0.152442" status="run">
		<system-out>3000 mutants of 37 case files (seed 1): 274 accepted by check, 2726 refused with a message, 0 defects
</system-out>
	</testcase>
</testsuite>
