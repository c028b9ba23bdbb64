# The command line as a user meets it: bad input gets one line naming the file,
# a non-zero exit and no output; good input writes every frame and the report.
add_test(NAME cli.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:morph>)
add_test(NAME cli.run_and_demo COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_and_demo.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.bad_input cli.run_and_demo PROPERTIES LABELS "cpu;cli" TIMEOUT 300)
add_test(NAME cli.gpu_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gpu_run.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.gpu_run PROPERTIES LABELS "gpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
# `morph plot`: PNG (signature, size) and SVG (a polyline per series, labels); bad input leaves no picture.
add_test(NAME cli.plot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.plot PROPERTIES LABELS "cpu;cli" TIMEOUT 300)
# `morph run --gltf` checked by the Khronos glTF Validator (npm gltf-validator,
# installed into BUILD/npm by `scripts/dev.sh test`): any error fails. Skips
# (77) without node or the validator, except under CI=true.
add_test(NAME cli.gltf_validator
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator.sh $<TARGET_FILE:morph> ${PROJECT_BINARY_DIR}/npm)
set_tests_properties(cli.gltf_validator PROPERTIES LABELS "cpu;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
# `morph rig`: frames from a weights CSV, exact neutral and single targets, bad input, GPU against CPU.
add_test(NAME cli.rig COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig.sh $<TARGET_FILE:morph>)
set_tests_properties(cli.rig PROPERTIES LABELS "cpu;gpu;cli" TIMEOUT 300)
