# The longest gtest tests and the seconds each took in the sanitized suite on a 2-core machine
# (ctest --preset sanitize -j2; the release suite has the same order, roughly 3x faster).
# ctest starts tests by falling cost; after a run it keeps its own measured times
# (Testing/Temporary/CTestCostData.txt) and prefers those.
set(_tsun_test_costs
  "RealDems/Look.ReadsAsAnInkPainting/st_helens_1080" 190
  "Samples/FourK.IsTheSamePaintingLarger/li_river_2160" 110
  "Samples/FourK.IsTheSamePaintingLarger/karakoram_2160" 110
  "Samples/Proxy.HalfTheSizeIsTheSamePainting/li_river_1080" 35
  "Samples/Proxy.HalfTheSizeIsTheSamePainting/karakoram_1080" 35
  "BadInputCorpus.EveryCaseIsRefusedCleanly" 150
  "RealDems/StylesApart.EachStyleMeetsItsGoalsAndIsToldFromTheOthers/li_river" 120
  "RealDems/StylesApart.EachStyleMeetsItsGoalsAndIsToldFromTheOthers/karakoram" 117
  "RealDems/StylesApart.EachStyleMeetsItsGoalsAndIsToldFromTheOthers/st_helens" 93
  "RealDems/Look.ReadsAsAnInkPainting/karakoram_1080" 90
  "RealDems/Look.ReadsAsAnInkPainting/li_river_1080" 85
  "Styles.EveryDeclaredParameterChangesTheStrokes" 80
  "Prepare.RenderUsesTheCacheRebuildsAStaleOneAndDistrustsACorruptOne" 60
  "Styles.DarkerRockGetsMoreInkPerArea" 57
  "RealDems/Look.ReadsAsAnInkPainting/st_helens" 55
  "RealDems/Look.ReadsAsAnInkPainting/karakoram" 42
  "RealDems/Look.ReadsAsAnInkPainting/li_river" 31
  "Paint2d.TheSamplePaintsItsLayersAndTheyAddUp" 27
  "Faults.KilledWhileWritingLeavesNoFrameAndSkipExistingCompletes" 26
  "Render.FarmProgressLines" 26
  "Styles.StrokesKeepTheirIdsAndParametersBetweenFrames" 24
)
while(_tsun_test_costs)
  list(POP_FRONT _tsun_test_costs _name _cost)
  set_tests_properties("${_name}" PROPERTIES COST ${_cost})
endwhile()
