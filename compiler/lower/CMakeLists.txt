# Lowering: the job IR (all a back-end sees), a checked standard program lowered to it, and
# one section compiled into a job (retargeting by calibrated IK, touches, cycle time).
# The job IR on its own: what the back-ends link, and nothing of lowering.
add_library(weldc_job job.cc)
target_link_libraries(weldc_job PUBLIC weldc_front weldc_runtime)

add_library(weldc_lower
  lower.cc
  pendant.cc
  section_job.cc
  simulate_job.cc
)
target_link_libraries(weldc_lower PUBLIC weldc_job weldc_sema)

weldc_test(lower_test section_job_test.cc)
target_link_libraries(lower_test PRIVATE weldc_lower)
target_compile_definitions(lower_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
