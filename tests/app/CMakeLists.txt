# End-to-end: the testbed binary on the shipped scenarios, as a user runs it.
testbed_add_test(NAME app_test SOURCES run_test.cc bad_input_test.cc render_test.cc lines_test.cc
                 force_run_test.cc force_study_test.cc hil_test.cc draw_image_test.cc
                 fingerprint_program_test.cc physics_fidelity_test.cc io_error_test.cc
                 report_command_test.cc
                 LIBS nlohmann_json::nlohmann_json opencv_imgproc testbed_media_io testbed_sim)
target_compile_definitions(app_test PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(app_test testbed)

# report.html checked in headless Chromium (skipped, exit 77, where Chromium cannot start).
add_test(NAME ReportInBrowser.EveryImageAndVideoLoadsAndThePageFits1280px
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.sh $<TARGET_FILE:testbed>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_in_browser)
set_tests_properties(ReportInBrowser.EveryImageAndVideoLoadsAndThePageFits1280px PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 600)

# The ur backend against `testbed virtual ur` on loopback (both child processes).
testbed_add_test(NAME ur_hil_test SOURCES ur_backend_test.cc
                 LIBS nlohmann_json::nlohmann_json testbed_tasks testbed_scenario testbed_hal_ur
                 LABELS realtime)
target_compile_definitions(ur_hil_test PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(ur_hil_test testbed)

# On a real UR (opt-in): cmake -DTESTBED_UR_ROBOT_HOST=192.168.1.10. The arm holds its pose for
# 2 s through the ur backend (readiness checks, the control program, the watchdog); nothing in
# it moves the arm. docs/ur.md, "Run on a real UR", before the first run.
set(TESTBED_UR_ROBOT_HOST "" CACHE STRING "A real UR's address: adds the real-robot tests")
if(TESTBED_UR_ROBOT_HOST)
  add_test(NAME RealUr.HoldsItsPoseThroughTheUrBackend
           COMMAND $<TARGET_FILE:testbed> run ${PROJECT_SOURCE_DIR}/scenarios/ur5_lines_ik.yaml
                   --no-render --set task.type=hold --set task.hold_s=2 --set duration_s=5
                   --set devices.arm.backend=ur --set devices.arm.ur.host=${TESTBED_UR_ROBOT_HOST}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/real_ur_hold)
  set_tests_properties(RealUr.HoldsItsPoseThroughTheUrBackend PROPERTIES TIMEOUT 60)
endif()
if(TESTBED_SANITIZE)
  target_compile_definitions(ur_hil_test PRIVATE TESTBED_SANITIZED=1)
endif()

# The serial backend against `testbed virtual sensor` through a pty (both child processes).
testbed_add_test(NAME serial_hil_test SOURCES serial_backend_test.cc
                 LIBS nlohmann_json::nlohmann_json testbed_hal_serial
                 LABELS realtime)
target_compile_definitions(serial_hil_test PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(serial_hil_test testbed)

# On a real serial force sensor (opt-in): cmake -DTESTBED_SERIAL_SENSOR_PORT=/dev/ttyACM0
# [-DTESTBED_SERIAL_SENSOR_PROTOCOL=optoforce]. The simulated cell holds its pose for 2 s with
# the plate force read from the sensor through the serial backend; nothing real moves.
set(TESTBED_SERIAL_SENSOR_PORT "" CACHE STRING "A real serial force sensor's port: adds its test")
set(TESTBED_SERIAL_SENSOR_PROTOCOL "arduino" CACHE STRING "arduino or optoforce")
set(TESTBED_SERIAL_SENSOR_SENSITIVITY "[1,1,1]" CACHE STRING
    "optoforce: counts per N, x y z, from the sensor's calibration sheet")
if(TESTBED_SERIAL_SENSOR_PORT)
  add_test(NAME RealSerialSensor.ReadsThroughTheSerialBackend
           COMMAND $<TARGET_FILE:testbed> run ${PROJECT_SOURCE_DIR}/scenarios/irb120_force_step.yaml
                   --no-render --set task.type=hold --set task.hold_s=2 --set duration_s=5
                   --set devices.plate.backend=serial
                   --set devices.plate.serial.port=${TESTBED_SERIAL_SENSOR_PORT}
                   --set devices.plate.serial.protocol=${TESTBED_SERIAL_SENSOR_PROTOCOL}
                   --set devices.plate.serial.sensitivity_counts_per_N=${TESTBED_SERIAL_SENSOR_SENSITIVITY}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/real_serial_sensor)
endif()

# The abb backend against `testbed virtual abb` on loopback (both child processes).
testbed_add_test(NAME abb_hil_test SOURCES abb_backend_test.cc
                 LIBS nlohmann_json::nlohmann_json testbed_net
                 LABELS realtime)
target_compile_definitions(abb_hil_test PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(abb_hil_test testbed)
if(TESTBED_SANITIZE)
  target_compile_definitions(abb_hil_test PRIVATE TESTBED_SANITIZED=1)
endif()

# On a real IRC5 (opt-in): cmake -DTESTBED_ABB_ROBOT_HOST=192.168.125.1. The IRB120 moves to the
# model's home pose (30 % of its joint speeds) and holds it for 2 s at 250 Hz through the abb
# backend (RWS readiness, the RAPID module, EGM, the watchdogs); the force devices on mock, so
# no Force Control option is needed.
# docs/abb.md, "Run on a real IRB120", before the first run.
set(TESTBED_ABB_ROBOT_HOST "" CACHE STRING "A real IRC5's address: adds the real-robot tests")
if(TESTBED_ABB_ROBOT_HOST)
  add_test(NAME RealAbb.HoldsItsPoseThroughTheAbbBackend
           COMMAND $<TARGET_FILE:testbed> run ${PROJECT_SOURCE_DIR}/scenarios/irb120_hold.yaml
                   --no-render --set task.hold_s=2 --set duration_s=5
                   --set devices.arm.backend=abb --set devices.arm.abb.host=${TESTBED_ABB_ROBOT_HOST}
                   --set devices.tool_force.backend=mock --set devices.wrist.backend=mock
                   --set devices.plate.backend=mock
                   --out ${CMAKE_CURRENT_BINARY_DIR}/real_abb_hold)
  set_tests_properties(RealAbb.HoldsItsPoseThroughTheAbbBackend PROPERTIES TIMEOUT 60)
endif()
# Not in a unity batch (TESTBED_UNITY_BUILD): file-local helpers named as a neighbour's.
set_source_files_properties(force_run_test.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
