# The viewer: the record reader and the page (doctest), and the page in a real browser (headless Chromium).
find_package(nlohmann_json REQUIRED)
add_executable(test_viewer test_record_file.cpp test_page.cpp test_hostile_records.cpp)
target_link_libraries(test_viewer PRIVATE ezskiros_viewer ezskiros_view_commands ezs_doctest_main nlohmann_json::nlohmann_json)
target_include_directories(test_viewer PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src)
target_compile_definitions(test_viewer PRIVATE EZS_VIEWER_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  EZS_VIEWER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
ezskiros_warnings(test_viewer)
doctest_discover_tests(test_viewer TEST_PREFIX "viewer.")

# The page's record-over-time functions, under Node's test runner.
find_program(EZS_NODE_FOR_TESTS node)
add_test(NAME viewer.timeline COMMAND ${EZS_NODE_FOR_TESTS} --test ${CMAKE_CURRENT_SOURCE_DIR}/timeline.test.mjs)

if(EZS_BUILD_SIM)
  # The demo writes its record and the page next to it, and says where.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/browser)
  add_test(NAME viewer.demo_writes_page
    COMMAND ${CMAKE_COMMAND} -E chdir ${work} $<TARGET_FILE:ezskiros> demo --quiet)
  set_tests_properties(viewer.demo_writes_page PROPERTIES FIXTURES_SETUP viewer_page
    PASS_REGULAR_EXPRESSION "record written to demo-record.json\nviewer written to demo-record.html")
  file(MAKE_DIRECTORY ${work})
  # The grasp, seen in Chromium: skipped (exit 77) where Chromium or chromedriver is not installed.
  add_test(NAME viewer.browser.cup_between_fingers
    COMMAND ${EZS_NODE_FOR_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_grasp.mjs ${work}/demo-record.html ${work}/grasp.png)
  set_tests_properties(viewer.browser.cup_between_fingers PROPERTIES FIXTURES_REQUIRED viewer_page SKIP_RETURN_CODE 77
    LABELS browser TIMEOUT 120 PASS_REGULAR_EXPRESSION "the cup is between the fingers")
  # The real UR5's collision meshes drawn (where ../shared/robots is).
  get_filename_component(robots ${PROJECT_SOURCE_DIR}/../shared/robots ABSOLUTE)
  set(ur5 ${robots}/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf)
  if(EXISTS ${ur5})
    add_test(NAME viewer.ur5_writes_page COMMAND ${CMAKE_COMMAND} -E chdir ${work} $<TARGET_FILE:ezskiros> demo --quiet
      --robot ${ur5} --package-path ${robots} --record ur5-record.json)
    set_tests_properties(viewer.ur5_writes_page PROPERTIES FIXTURES_SETUP viewer_ur5_page
      PASS_REGULAR_EXPRESSION "record written to ur5-record.json\nviewer written to ur5-record.html")
    add_test(NAME viewer.browser.ur5_meshes COMMAND ${EZS_NODE_FOR_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_meshes.mjs
      ${work}/ur5-record.html ${work}/ur5-record.json ${work}/ur5.png)
    set_tests_properties(viewer.browser.ur5_meshes PROPERTIES FIXTURES_REQUIRED viewer_ur5_page SKIP_RETURN_CODE 77
      LABELS browser TIMEOUT 120 PASS_REGULAR_EXPRESSION "the UR5's meshes are drawn")
  endif()
  # The plots of the same record.
  add_test(NAME viewer.plot_demo COMMAND $<TARGET_FILE:ezskiros> plot ${work}/demo-record.json)
  set_tests_properties(viewer.plot_demo PROPERTIES FIXTURES_REQUIRED viewer_page
    PASS_REGULAR_EXPRESSION "plot written to [^\n]*demo-record-joints.png\nplot written to [^\n]*demo-record-planning.png")
endif()
