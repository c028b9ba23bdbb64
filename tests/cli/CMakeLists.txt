# The command line as a user meets it: bad input gets one line naming the file,
# a non-zero exit and no output; good input writes every frame and the report.
add_test(NAME cli.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:morph>)
add_test(NAME cli.run_and_demo COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_and_demo.sh $<TARGET_FILE:morph>)
add_test(NAME cli.bad_corpus COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_corpus.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.bad_corpus PROPERTIES LABELS "cpu;cli" TIMEOUT 300)
# 10^7 triangles generated: minutes and gigabytes, so not in the sanitizer run.
add_test(NAME cli.huge_mesh COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_corpus.sh $<TARGET_FILE:morph> --huge)
set_tests_properties(cli.huge_mesh PROPERTIES LABELS "cpu;cli;large" TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME cli.progress_and_help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/progress_and_help.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.progress_and_help PROPERTIES LABELS "cpu;cli" TIMEOUT 120)
# A PLY input's frames are that PLY with new coordinates and normals.
add_test(NAME cli.ply_frames COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ply_frames.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.ply_frames PROPERTIES LABELS "cpu;cli" TIMEOUT 120)
# --help lists exactly what the parser accepts: every listed value of every
# option that lists values is run, and values not listed are refused.
add_test(NAME cli.help_parser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_parser.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.help_parser PROPERTIES LABELS "cpu;cli" TIMEOUT 300)
# `morph run`'s summary: edges, volume and area of the method and linear, and a
# line when the method stretches edges more than linear (a bent tube).
add_test(NAME cli.shape_summary COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shape_summary.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.shape_summary PROPERTIES LABELS "cpu;cli" TIMEOUT 120)
add_test(NAME cli.quality COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quality.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.quality PROPERTIES LABELS "cpu;cli" TIMEOUT 120)
add_test(NAME cli.per_part COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/per_part.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.per_part PROPERTIES LABELS "cpu;cli" TIMEOUT 120)
add_test(NAME cli.regions COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regions.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.regions PROPERTIES LABELS "cpu;cli" TIMEOUT 120)
add_test(NAME cli.interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh $<TARGET_FILE:morph>)
# docs/outputs.md: folders replaced whole, failed commits undone, no output onto
# an input, killed runs' staging removed, concurrent runs refused clearly.
add_test(NAME cli.outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outputs.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.outputs PROPERTIES LABELS "cpu;cli" TIMEOUT 300)
set_tests_properties(cli.bad_input cli.run_and_demo cli.interrupt PROPERTIES LABELS "cpu;cli" TIMEOUT 300)
add_test(NAME cli.gpu_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gpu_run.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.gpu_run PROPERTIES LABELS "gpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME cli.determinism COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.determinism PROPERTIES LABELS "gpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME cli.device_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/device_faults.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.device_faults PROPERTIES LABELS "gpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
# OBJ frames keep FROM's polygons, vt, groups, materials and smoothing groups,
# with fresh normals and mtllib names that reach FROM's .mtl (the ICT face too).
add_test(NAME cli.obj_structure COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/obj_structure.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.obj_structure PROPERTIES LABELS "cpu;cli" TIMEOUT 120)
# Blender's OBJ importer on those frames: a UV layer, the quads, the .mtl's
# material. Skips (77) without Blender.
add_test(NAME cli.obj_blender COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/obj_blender.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.obj_blender PROPERTIES LABELS "cpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
# `morph plot`: PNG (signature, size) and SVG (a polyline per series, labels); bad input leaves no picture.
add_test(NAME cli.plot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.plot PROPERTIES LABELS "cpu;cli" TIMEOUT 300)
# `morph run --gltf` checked by the Khronos glTF Validator (npm gltf-validator,
# installed into BUILD/npm by `scripts/dev.sh test`): any error fails. Skips
# (77) without node or the validator, except under CI=true.
add_test(NAME cli.gltf_validator
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator.sh $<TARGET_FILE:morph> ${PROJECT_BINARY_DIR}/npm)
set_tests_properties(cli.gltf_validator PROPERTIES LABELS "cpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
# glTF in -> glTF out: the input asset kept and the morph added, every method,
# --duration/--fps, errors; the shared robot too (skipped when absent).
add_test(NAME cli.gltf_asset COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_asset.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.gltf_asset PROPERTIES LABELS "cpu;cli" TIMEOUT 300)
# Rigs to glTF: in-betweens per target, the weights animation, the round trip
# back through `morph rig FILE.glb`; the ICT face too (skipped when absent).
add_test(NAME cli.gltf_rig COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_rig.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.gltf_rig PROPERTIES LABELS "cpu;cli" TIMEOUT 300)
# `morph run --gltf` in a real viewer: three.js's GLTFLoader in headless
# Chromium (Debian's chromium; three and playwright-core from npm in
# BUILD/npm) plays the animation; the positions and a screenshot's silhouette
# at mid-animation match the engine's t = 0.5 frame. The pictures stay in
# BUILD/tests/cli/gltf_viewer/. Skips (77) without chromium, node or the npm
# tools, except under CI=true.
add_test(NAME cli.gltf_viewer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_viewer.sh $<TARGET_FILE:morph> ${PROJECT_BINARY_DIR}/npm
          ${CMAKE_CURRENT_BINARY_DIR}/gltf_viewer)
set_tests_properties(cli.gltf_viewer PROPERTIES LABELS "cpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
# `morph render`: PNG size, no validation messages, bad input leaves no picture.
add_test(NAME cli.render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.render PROPERTIES LABELS "gpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
# `morph rig`: frames from a weights CSV, exact neutral and single targets, bad input, GPU against CPU.
add_test(NAME cli.rig COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.rig PROPERTIES LABELS "cpu;gpu;cli" TIMEOUT 300)
# `morph rig` on a Live Link Face–style CSV through an ARKit --map, on the ICT face kit (skips without it).
add_test(NAME cli.rig_capture COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig_capture.sh $<TARGET_FILE:morph>
         ${PROJECT_SOURCE_DIR}/../shared/data)
set_tests_properties(cli.rig_capture PROPERTIES LABELS "cpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
# tools/ calls the engine through its public headers only: any #include of an
# engine/src/ header (or a link to morph_engine_internal) under tools/ fails,
# naming the file and line.
add_test(NAME cli.no_internal_headers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_internal_headers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.no_internal_headers PROPERTIES LABELS "cpu;cli" TIMEOUT 60)
