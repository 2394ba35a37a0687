# Wire types generated from uavsim.idl at build time (fastddsgen output is
# not byte-stable, so it is never committed). Built without the project's
# warnings: the generated code is not ours to fix.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(UAVSIM_IDL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(UAVSIM_IDL_GEN_FILES
  ${UAVSIM_IDL_GEN_DIR}/uavsim.h
  ${UAVSIM_IDL_GEN_DIR}/uavsim.cxx
  ${UAVSIM_IDL_GEN_DIR}/uavsimPubSubTypes.h
  ${UAVSIM_IDL_GEN_DIR}/uavsimPubSubTypes.cxx
)
add_custom_command(
  OUTPUT ${UAVSIM_IDL_GEN_FILES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${UAVSIM_IDL_GEN_DIR}
  COMMAND ${FASTDDSGEN} -replace -d ${UAVSIM_IDL_GEN_DIR} uavsim.idl
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uavsim.idl
  COMMENT "fastddsgen uavsim.idl"
  VERBATIM
)

add_library(uavsim_idl STATIC
  ${UAVSIM_IDL_GEN_DIR}/uavsim.cxx
  ${UAVSIM_IDL_GEN_DIR}/uavsimPubSubTypes.cxx
)
# Consumers include "uavsim.h" / "uavsimPubSubTypes.h"; SYSTEM keeps the
# generated headers' warnings out of the project's -Wall -Wextra -Wpedantic.
target_include_directories(uavsim_idl SYSTEM PUBLIC ${UAVSIM_IDL_GEN_DIR})
target_link_libraries(uavsim_idl PUBLIC fastcdr fastrtps)
set_target_properties(uavsim_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
