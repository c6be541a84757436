find_package(GTest REQUIRED)
include(GoogleTest)

# Under ASan/UBSan (./test --sanitize) everything runs 3–5 times slower: the time limits grow
# with it (EASYTOY_TIMEOUT_SCALE multiplies each test's TIMEOUT).
if(EASYTOY_SANITIZE)
  set(EASYTOY_TIMEOUT_SCALE 5)
else()
  set(EASYTOY_TIMEOUT_SCALE 1)
endif()
function(easytoy_timeout out seconds)
  math(EXPR scaled "${seconds} * ${EASYTOY_TIMEOUT_SCALE}")
  set(${out} ${scaled} PARENT_SCOPE)
endfunction()
easytoy_timeout(recipe_timeout 600)
easytoy_timeout(discovery_timeout 60)
easytoy_timeout(core_timeout 1500)

# One executable per core module: tests/core/<module>_test.cpp -> test_<module>.
file(GLOB EASYTOY_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
foreach(src ${EASYTOY_CORE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_test$" "" module ${name})
  add_executable(test_${module} ${src})
  target_link_libraries(test_${module} PRIVATE easytoy_core easytoy_warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${module} PRIVATE
    EASYTOY_TESTDATA="${PROJECT_SOURCE_DIR}/../shared/testdata"
    EASYTOY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    EASYTOY_CLI="$<TARGET_FILE:easytoy-cli>")
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT ${discovery_timeout}
    PROPERTIES LABELS core TIMEOUT ${core_timeout})
endforeach()

# Recipe tests: each tests/recipes/*.sh runs easytoy-cli on recipes and checks the outputs.
file(GLOB EASYTOY_RECIPE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/recipes/*.sh)
foreach(script ${EASYTOY_RECIPE_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME recipe.${name} COMMAND bash ${script} $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(recipe.${name} PROPERTIES LABELS recipe TIMEOUT ${recipe_timeout})
endforeach()

# Replays are deterministic: the sample teddy and every corpus toy, each run twice in two
# processes, write the same bytes (one test a recipe, so ctest spreads them over both cores).
# The toys whose patterns use auto_darts are in again: their darts differed once in session 7
# (bunny, 1 of 3 clean runs); with today's seam cut they gave the same bytes in every run since
# (the five of them replayed twice, the bunny's darted patterns also under valgrind, 0 errors,
# and with MALLOC_PERTURB_ 85 and 170).
# Session 11 saw the bunny's darts differ again (2 of 10 runs). Session 12 found why: CGAL's
# corefinement rounds each crossing point from an interval whose low bits follow the order it found
# the crossing in (memory addresses), so the merged body's curve vertices moved by an ulp from run
# to run, and the flattening and the dart search amplified it. src/core/ops/corefine_nodes.h now
# recomputes every crossing from its sorted corners; the bunny's body gave the same bits in 120 of
# 120 runs, so it is replayed here again with the others.
file(GLOB EASYTOY_REPLAY_RECIPES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/corpus/*.json)
foreach(recipe ${PROJECT_SOURCE_DIR}/examples/teddy.json ${EASYTOY_REPLAY_RECIPES})
  get_filename_component(name ${recipe} NAME_WE)
  add_test(NAME determinism.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism/replay_twice.sh $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR} ${recipe})
  set_tests_properties(determinism.${name} PROPERTIES LABELS determinism TIMEOUT ${recipe_timeout})
endforeach()

# The corpus toys whose patterns pass ../shared/tools/patcheck.py (issue 19's rules) keep passing.
# Session 12: the fish and the imported bear joined the owl when seam edges got ratios that vary
# along their seam (flatten_patches.h). Session 13: spot.obj, when suggest_seams cut again a piece
# that flattened with an edge over 50 % (it was at 65 %), and the bird, when mirrored seams ending
# on one seam met it at one point (it had a 0.6 µm stretch "8 % apart"); the star, now with
# auto_darts (1.7 %). The others and what they miss: docs/performance.md,
# "Pattern corpus".
# Session 17: the bear left the list. Its darts P and Q crossed their own sides once laid flat
# (auto_darts now cuts such a dart back or leaves it out), so it is at 3.2 % with a warning that
# says so, which the issue allows and patcheck's --strain 0.03 does not.
# The toys whose outlines are all clean too (no piece crosses itself) are checked for that: the
# owl since session 17 (its front is searched again when a piece crosses itself).
# Session 18: the cat joined both lists when seams were routed through cone tips beside them (its
# ears had an edge 81 % off); the imported bear joined the clean outlines when a piece laid out
# in a curl is cut where the curl turns.
# Session 23: the bear joined both lists when flatten tried stiffer contacts where the default
# could not part a crossing outline: the search goes another way and reaches 2.8 % in 14 pieces
# (before, two thin strips were left at 3.2 %, too small to split without cutting slivers).
# Session 25: the elephant joined them when it was sewn where its parts join (seam "joins")
# instead of along its outline from the front, whose one piece of trunk, belly and legs' tops
# crossed itself laid flat: 16 pieces at 2.8 %. The bunny came back to the full rules when its
# joins were sewn beside its outline (20 pieces at 2.5 %; see below for session 24).
set(EASYTOY_CLEAN_OUTLINES bear bear_mesh bird bunny cat dinosaur elephant fish octopus owl ring snowman star)
foreach(toy bear bear_mesh bird bunny cat dinosaur elephant fish octopus owl ring snowman star)
  set(clean "")
  if(toy IN_LIST EASYTOY_CLEAN_OUTLINES)
    set(clean "--clean-outlines")
  endif()
  add_test(NAME corpus.${toy}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corpus/patcheck_toy.sh $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR} ${toy} ${clean})
  set_tests_properties(corpus.${toy} PROPERTIES LABELS corpus TIMEOUT ${recipe_timeout})
endforeach()

# Session 21: dino_mesh (CGAL's dino.off imported) sews: no sliver (its claws' tips were 7), no
# pair over 0.5 % (191 %), no degenerate flat triangle (700); its strain (3.6 %) and one edge 68 %
# off still miss, so only those rules are enforced for it.
add_test(NAME corpus.dino_mesh
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corpus/patcheck_toy.sh $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR} dino_mesh --sews)
set_tests_properties(corpus.dino_mesh PROPERTIES LABELS corpus TIMEOUT ${recipe_timeout})
# Session 23: spot sews and every piece can be cut out (its crossing dart tip parted by stiffer
# contacts), at 3.3 % in 21 pieces: the strain rule is not enforced for it.
# Session 24: the bunny joined it. Its foot piece crossed itself (three darts and four seams'
# ends round the saddle where the foot meets the body); suggest_seams now takes those seams out
# again (pattern/untangle_seams), and the pieces left reach 4.1 %, with a warning that says so.
# Session 25: the bunny left this list (above). Spot is held to the strain it reaches (3.3 %)
# with some margin.
foreach(toy_strain spot:3.5)
  string(REPLACE ":" ";" pair ${toy_strain})
  list(GET pair 0 toy)
  list(GET pair 1 strain)
  add_test(NAME corpus.${toy}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corpus/patcheck_toy.sh $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR} ${toy} --sews --clean-outlines --max-strain ${strain})
  set_tests_properties(corpus.${toy} PROPERTIES LABELS corpus TIMEOUT ${recipe_timeout})
endforeach()

# The stuffed preview of a toy whose pieces once made it fall back to the pattern's own triangles
# (issue 20, session 18: the bird's beak; minutes of preview before, 4 s after; session 19: the
# bunny, whose re-meshed foot had a triangle with two corners at one place: 886 s, not converged,
# before, 1.8 s after).
foreach(toy bird bunny)
  add_test(NAME preview.${toy}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corpus/preview_toy.sh $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR} ${toy})
  set_tests_properties(preview.${toy} PROPERTIES LABELS corpus TIMEOUT ${recipe_timeout})
endforeach()
# The bird's rough preview (the window's first result): its folded piece re-meshed coarse, the
# dart closed across near its tip now split (sim_mesh), 1,162 triangles; 3,296 before (issue 20).
add_test(NAME preview.bird_rough
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corpus/preview_toy.sh $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR} bird rough 2000)
set_tests_properties(preview.bird_rough PROPERTIES LABELS corpus TIMEOUT ${recipe_timeout})

# Random designs (issue 22, item 2): scripts/design-soak builds 50 toys from seed 1 the way users
# build them (parts inflated or primitives, merged, mirrored, deformed, painted, seams drawn or
# suggested, patterns with and without auto_darts, undo/redo, save and reopen) and checks every
# pattern report: no crash, no refused patterns/suggest_seams on a valid toy, no sliver, no flipped
# flat triangle, every sewing pair within 0.5 %. A design that fails is written to soak-found/ in
# the build folder (design-<seed>.json), to be copied to tests/soak/found by hand;
# tests/soak/found/KNOWN.md lists the open defects, which do not fail the test (a crash always
# does). soak.found replays every tests/soak/found/*.json.
# Each design gets 60 s and 2 GB of address space (none under ASan, which reserves terabytes).
math(EXPR soak_design_timeout "60 * ${EASYTOY_TIMEOUT_SCALE}")
if(EASYTOY_SANITIZE)
  set(soak_mem 0)
else()
  set(soak_mem 2048)
endif()
easytoy_timeout(soak_timeout 400)
# soak.found replays every recipe kept (27 since seeds 251–502 were run, 5–45 s each on a loaded
# machine), so it gets more time than the 50 designs.
easytoy_timeout(soak_found_timeout 900)
add_test(NAME soak.designs
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/design-soak $<TARGET_FILE:easytoy-cli> ${CMAKE_CURRENT_BINARY_DIR}/soak-designs
                 --designs 50 --seed 1 --keep-found ${CMAKE_CURRENT_BINARY_DIR}/soak-found
                 --known ${PROJECT_SOURCE_DIR}/tests/soak/found/KNOWN.md
                 --timeout ${soak_design_timeout} --mem-limit-mb ${soak_mem})
add_test(NAME soak.found
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak/replay_found.sh $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR}
                 --timeout ${soak_design_timeout} --mem-limit-mb ${soak_mem})
set_tests_properties(soak.designs PROPERTIES LABELS soak TIMEOUT ${soak_timeout})
set_tests_properties(soak.found PROPERTIES LABELS soak TIMEOUT ${soak_found_timeout})

# Source checks: no class or struct name defined twice (an ODR violation that compiles).
add_test(NAME lint.odr COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-odr ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(lint.odr PROPERTIES LABELS lint TIMEOUT 60)
# No include from a lower layer to a higher one, in the order of docs/ARCHITECTURE.md.
add_test(NAME lint.layers COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-layers ${PROJECT_SOURCE_DIR})
set_tests_properties(lint.layers PROPERTIES LABELS lint TIMEOUT 60)

add_subdirectory(fuzz)

if(EASYTOY_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
