# Scene (3D export) extras: the validation tests read the shipped examples (io) and re-import the
# exported files with assimp; CLI tests of `bhadyn export-3d`, and the glb read by a second,
# independent reader (tests/scene/read_glb.py: python's json and struct).
foreach(target test_scene_validation test_scene_test)
  if(TARGET ${target})
    target_link_libraries(${target} PRIVATE bhadyn::io)
  endif()
endforeach()

# CLI: bad states, formats, mode numbers and folders are input errors (exit 2) naming the option.
set(_scene_example ${PROJECT_SOURCE_DIR}/examples/rotary-pendulum-12in.json)
set(_scene_env BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library)
set(_scene_out ${CMAKE_CURRENT_BINARY_DIR}/scene_cli)
file(MAKE_DIRECTORY ${_scene_out})
bhadyn_cli_test(cli.export3d.bad_state 2 ARGS export-3d ${_scene_example} --state modal
                -o ${_scene_out}/x.glb ENV ${_scene_env}
                STDERR "--state: expected statics, undeformed, mode N or forced RPM, got 'modal'")
bhadyn_cli_test(cli.export3d.mode_without_number 2 ARGS export-3d ${_scene_example} --state mode
                -o ${_scene_out}/x.glb ENV ${_scene_env} STDERR "--state: 'mode' takes 1 value")
bhadyn_cli_test(cli.export3d.mode_out_of_range 2 ARGS export-3d ${_scene_example} --state mode 99
                -o ${_scene_out}/x.glb ENV ${_scene_env}
                STDERR "--state: mode 99: the modal result has 20 modes \\(1 to 20\\)")
bhadyn_cli_test(cli.export3d.bad_extension 2 ARGS export-3d ${_scene_example} --state statics
                -o ${_scene_out}/x.gltf ENV ${_scene_env}
                STDERR "-o: cannot tell the 3D format from .*x.gltf.*glb, .obj, .stl or .ply")
bhadyn_cli_test(cli.export3d.bad_format 2 ARGS export-3d ${_scene_example} --state statics
                --format fbx -o ${_scene_out}/x.glb ENV ${_scene_env}
                STDERR "--format: expected glb, obj, stl or ply, got 'fbx'")
bhadyn_cli_test(cli.export3d.bad_exaggeration 2 ARGS export-3d ${_scene_example} --state statics
                --exaggeration 0 -o ${_scene_out}/x.glb ENV ${_scene_env}
                STDERR "--exaggeration: expected a positive factor")
bhadyn_cli_test(cli.export3d.missing_folder 2 ARGS export-3d ${_scene_example} --state statics
                -o ${_scene_out}/no/such/folder/x.glb ENV ${_scene_env}
                STDERR "-o: the folder .* does not exist")
bhadyn_cli_test(cli.export3d.nothing_excites 2 ARGS export-3d ${_scene_example} --state forced 120
                -o ${_scene_out}/x.glb ENV ${_scene_env} STDERR "--state: forced: nothing excites")
# Writes obj + mtl and says what it wrote (counts: regression pins of the mesh; the geometry is
# validated in scene_validation.cpp and export_validation.cpp).
bhadyn_cli_test(cli.export3d.obj 0 ARGS export-3d ${_scene_example} --state statics
                --exaggeration 20 --colour side-force -o ${_scene_out}/statics.obj --json -
                ENV ${_scene_env}
                JSON format = obj frames 1 1 vertices 46142 46142 triangles 91048 91048)
# (FILES in a test of its own: expect_run.cmake's FILE_CHECKS loop reuses the JSON loop's `last`.)
bhadyn_cli_test(cli.export3d.obj_files 0 ARGS export-3d ${_scene_example} --state undeformed
                -o ${_scene_out}/undeformed.obj ENV ${_scene_env}
                STDOUT "wrote .*undeformed.mtl.*wrote .*undeformed.obj"
                FILES ${_scene_out}/undeformed.mtl "newmtl wellbore" ${_scene_out}/undeformed.obj
                "mtllib undeformed.mtl")
bhadyn_cli_test(cli.export3d.forced_ply 0 ARGS export-3d
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --state forced 120
                --exaggeration 50 --colour stress -o ${_scene_out}/forced.ply ENV ${_scene_env}
                STDOUT "wrote .*forced.ply.*12 frame\\(s\\).*state: forced response at 120 rpm.*radial exaggeration: 50 x.*colour: stress amplitude"
                FILES ${_scene_out}/forced.ply "^ply\nformat ascii 1.0")
bhadyn_cli_test(cli.export3d.undeformed_stl 0 ARGS export-3d ${_scene_example} --state undeformed
                --format stl -o ${_scene_out}/undeformed.bin ENV ${_scene_env}
                STDOUT "wrote .*undeformed.bin.*state: undeformed")

# The second reader: the glb parsed with python's json and struct (tests/scene/read_glb.py)
# against the export's own summary: a still (statics) and an animated mode (12 morph targets).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(case statics mode)
    if(case STREQUAL "mode")
      set(_state mode 2)
      set(_frames 12)
    else()
      set(_state statics --exaggeration 10)
      set(_frames 1)
    endif()
    add_test(NAME cli.export3d.glb_second_reader.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scene/read_glb.py
                     $<TARGET_FILE:bhadyn> ${_scene_out}/${case}.glb ${_frames} --
                     export-3d ${_scene_example} --state ${_state})
    set_tests_properties(cli.export3d.glb_second_reader.${case} PROPERTIES LABELS cli
                         ENVIRONMENT ${_scene_env})
  endforeach()
endif()
