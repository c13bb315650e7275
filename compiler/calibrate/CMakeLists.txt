# What weldc calibrate reads and writes beside the runtime's identification: the measurement
# and jig tables, the touch plan for a manifest, the system file, the report, and whether an
# identification is a calibration at all. The driver keeps the command's options.
add_library(weldc_calibrate
  acceptance.cc
  measurements.cc
  report.cc
  system_file.cc
  touch_plan.cc
)
target_link_libraries(weldc_calibrate PUBLIC weldc_front weldc_runtime nlohmann_json::nlohmann_json PRIVATE weldc_build)
