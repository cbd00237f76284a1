# Scene (3D export) extras: the validation tests read the shipped examples (io) and re-import the
# exported files with assimp; CLI tests of `bhadyn export-3d`, and the glb read by a second,
# independent reader (tests/scene/read_glb.py: python's json and struct).
foreach(target test_scene_validation test_scene_test)
  if(TARGET ${target})
    target_link_libraries(${target} PRIVATE bhadyn::io)
  endif()
endforeach()
