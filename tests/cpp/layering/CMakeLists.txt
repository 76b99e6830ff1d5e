# A wrong-way include must fail to build: each check compiles one line, an include of a higher
# layer's header, against a lower layer's target, and passes only if the compiler reports that
# header missing. A right-way check built the same way must succeed, so that a failure means the
# include path and nothing else.

# twowheel_layering_check(<name> <layer target> <header> <expect: builds|missing>)
function(twowheel_layering_check name target header expect)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(WRITE ${source} "#include \"${header}\"\nint twowheel_layering_${name}() { return 0; }\n")
  add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(layering_${name} PRIVATE ${target})
  add_test(NAME layering.${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_${name})
  # Builds in the one build tree must not run at the same time.
  set_tests_properties(layering.${name} PROPERTIES RESOURCE_LOCK build_tree)
  if(expect STREQUAL "missing")
    string(REPLACE "." "\\." pattern "${header}")
    set_tests_properties(layering.${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "${pattern}: No such file|cannot open source file \"${header}\"|'${pattern}' file not found")
  endif()
endfunction()

twowheel_layering_check(control_sees_model twowheel_control twowheel/model/robot_model.hpp builds)
twowheel_layering_check(simulation_sees_terrain twowheel_simulation twowheel/terrain/floor_contact.hpp builds)
twowheel_layering_check(core_no_model twowheel_core twowheel/model/robot_params.hpp missing)
twowheel_layering_check(model_no_terrain twowheel_model twowheel/terrain/floor_profile.hpp missing)
twowheel_layering_check(model_no_control twowheel_model twowheel/control/controller.hpp missing)
twowheel_layering_check(terrain_no_observers twowheel_terrain twowheel/observers/low_pass_filter.hpp missing)
twowheel_layering_check(observers_no_control twowheel_observers twowheel/control/controller.hpp missing)
twowheel_layering_check(observers_no_terrain twowheel_observers twowheel/terrain/floor_profile.hpp missing)
twowheel_layering_check(control_no_terrain twowheel_control twowheel/terrain/centre_path.hpp missing)
twowheel_layering_check(control_no_simulation twowheel_control twowheel/simulation/simulator.hpp missing)
