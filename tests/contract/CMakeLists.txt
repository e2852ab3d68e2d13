# contract/: the definitions firmware, HAL and simulator share. pins_test also
# checks docs/wiring.md's pin table against kPinTable.
foreach(component params pins states telemetry)
  lm_unit_test(contract_${component}_test ${component}_test.cpp LIBS lm_contract)
endforeach()
target_compile_definitions(contract_pins_test PRIVATE LM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
