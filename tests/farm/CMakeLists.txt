# The farm test: a one-node Slurm cluster on localhost inks a sequence as an array job
# (tests/farm/slurm_farm_test.sh). About 40 s; root and Slurm needed, skipped without them
# (a failure under CI=true).
if(TARGET inkwell AND TARGET inkwell_gl)
  add_test(NAME farm.slurm_array COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_farm_test.sh $<TARGET_FILE:inkwell>)
  set_tests_properties(farm.slurm_array PROPERTIES LABELS "farm;samples" TIMEOUT 400 SKIP_RETURN_CODE 77)
endif()
