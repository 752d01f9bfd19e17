# The one-place test (ctest label `one_place`): a rolling law defined only here (probe_law.hpp,
# registered by extra_laws.hpp through registry.hpp's ROLLBENCH_EXTRA_LAWS_HEADER) must flow
# through the battery, the property suite, a small sweep and the benchmark listing with no edit
# anywhere else. The targets below are copies of the project's own targets (same sources, same
# options) compiled with the probe registered and with ROLLBENCH_MINIMAL_FAST_PATH (one fast
# step loop: the copies compile in a few minutes); one_place.sh runs them and compares the
# probe with the law whose equations it reuses (Model 5).

# rollbench_variant(NEW ORIGINAL [REPLACE old new ...]): a copy of target ORIGINAL (a static
# library or an executable) compiled with the probe registered, linked to the copies named in
# REPLACE instead of the originals.
set(_op_defs ROLLBENCH_EXTRA_LAWS_HEADER="${CMAKE_CURRENT_SOURCE_DIR}/extra_laws.hpp" ROLLBENCH_MINIMAL_FAST_PATH)
function(rollbench_variant new original)
  cmake_parse_arguments(V "" "" "REPLACE" ${ARGN})
  get_target_property(type ${original} TYPE)
  get_target_property(srcs ${original} SOURCES)
  get_target_property(dir ${original} SOURCE_DIR)
  set(abs)
  foreach(s IN LISTS srcs)
    if(IS_ABSOLUTE "${s}")
      list(APPEND abs "${s}")
    else()
      list(APPEND abs "${dir}/${s}")
    endif()
  endforeach()
  if(type STREQUAL "STATIC_LIBRARY")
    add_library(${new} STATIC ${abs})
  elseif(type STREQUAL "EXECUTABLE")
    add_executable(${new} ${abs})
  else()
    message(FATAL_ERROR "rollbench_variant: ${original} is a ${type}")
  endif()
  foreach(prop INCLUDE_DIRECTORIES COMPILE_OPTIONS COMPILE_DEFINITIONS INTERFACE_INCLUDE_DIRECTORIES
               INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_OPTIONS LINK_LIBRARIES INTERFACE_LINK_LIBRARIES
               LINK_OPTIONS)
    get_target_property(v ${original} ${prop})
    if(v)
      set(pairs ${V_REPLACE})
      while(pairs)
        list(POP_FRONT pairs from to)
        list(TRANSFORM v REPLACE "^${from}$" "${to}")
        list(TRANSFORM v REPLACE "<LINK_ONLY:${from}>" "<LINK_ONLY:${to}>")
      endwhile()
      set_property(TARGET ${new} PROPERTY ${prop} "${v}")
    endif()
  endforeach()
  target_compile_definitions(${new} PUBLIC ${_op_defs})
  # the copies are test tools: not built by default targets' consumers, only by `all`
endfunction()

set(_op_replace rollbench_singlecontact op_singlecontact rollbench_verification op_verification
    rollbench_assemblies op_assemblies rollbench_sweep op_sweep)
rollbench_variant(op_singlecontact rollbench_singlecontact REPLACE ${_op_replace})
rollbench_variant(op_verification rollbench_verification REPLACE ${_op_replace})
rollbench_variant(op_assemblies rollbench_assemblies REPLACE ${_op_replace})
rollbench_variant(op_sweep rollbench_sweep REPLACE ${_op_replace})
rollbench_variant(op_rollbench rollbench REPLACE ${_op_replace})
rollbench_variant(op_benchmarks rollbench_benchmarks REPLACE ${_op_replace})
rollbench_variant(op_law_property_tests law_property_tests REPLACE ${_op_replace})

add_test(NAME one_place_probe
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_place.sh $<TARGET_FILE:op_rollbench> $<TARGET_FILE:op_law_property_tests>
          $<TARGET_FILE:op_benchmarks> ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(one_place_probe PROPERTIES LABELS "one_place;properties" TIMEOUT 600)
