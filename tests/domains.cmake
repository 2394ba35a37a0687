# The one registry of the DDS domain ids of tests (issue 13). Every test that
# starts DDS participants takes its domain from here; an id registered twice
# stops the configure step with both users named.
#
# Ranges: `uavsim run` without --domain picks 1..99 (1 + pid % 99,
# kAutoDomainLast in cli/launch.hpp, read below), so a run started by hand
# never hears a test. Tests use 100..232 (232 is the largest id whose ports,
# 7400 + 250 * id + 249, stay below 65536).
#
# uavsim_domains(NAME FIRST [LAST]) reserves FIRST..LAST for NAME and sets
# UAVSIM_DOMAIN_<NAME> to FIRST in the including scope (tests/ and its
# subdirectories). uavsim_domain_definitions(TARGET NAME...) passes
# UAVSIM_DOMAIN_<NAME>=<id> to a C++ target.
file(STRINGS ${PROJECT_SOURCE_DIR}/cli/launch.hpp _auto_domain REGEX "kAutoDomainLast = [0-9]+;")
string(REGEX MATCH "[0-9]+" UAVSIM_RUN_DOMAIN_LAST "${_auto_domain}")
if(NOT UAVSIM_RUN_DOMAIN_LAST)
  message(FATAL_ERROR "tests/domains.cmake: kAutoDomainLast not found in cli/launch.hpp")
endif()
set(UAVSIM_TEST_DOMAIN_FIRST 100)
set(UAVSIM_TEST_DOMAIN_LAST 232)
math(EXPR _first_allowed "${UAVSIM_RUN_DOMAIN_LAST} + 1")
if(UAVSIM_TEST_DOMAIN_FIRST LESS _first_allowed)
  message(FATAL_ERROR "tests/domains.cmake: test domains must start above the launcher's 1..${UAVSIM_RUN_DOMAIN_LAST}")
endif()

function(uavsim_domains name first)
  set(last ${first})
  if(ARGC GREATER 2)
    set(last ${ARGV2})
  endif()
  if(first LESS UAVSIM_TEST_DOMAIN_FIRST OR last GREATER UAVSIM_TEST_DOMAIN_LAST OR last LESS first)
    message(FATAL_ERROR "tests/domains.cmake: ${name}: domains ${first}..${last} are outside the tests' "
                        "${UAVSIM_TEST_DOMAIN_FIRST}..${UAVSIM_TEST_DOMAIN_LAST}")
  endif()
  get_property(known GLOBAL PROPERTY UAVSIM_DOMAIN_NAMES)
  if(name IN_LIST known)
    message(FATAL_ERROR "tests/domains.cmake: ${name} is registered twice")
  endif()
  foreach(id RANGE ${first} ${last})
    get_property(owner GLOBAL PROPERTY UAVSIM_DOMAIN_OWNER_${id})
    if(owner)
      message(FATAL_ERROR "tests/domains.cmake: DDS domain ${id} is registered for both ${owner} and ${name}")
    endif()
    set_property(GLOBAL PROPERTY UAVSIM_DOMAIN_OWNER_${id} ${name})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY UAVSIM_DOMAIN_NAMES ${name})
  set(UAVSIM_DOMAIN_${name} ${first} PARENT_SCOPE)
endfunction()

function(uavsim_domain_definitions target)
  foreach(name ${ARGN})
    if(NOT DEFINED UAVSIM_DOMAIN_${name})
      message(FATAL_ERROR "tests/domains.cmake: no domain registered for ${name} (used by ${target})")
    endif()
    target_compile_definitions(${target} PRIVATE UAVSIM_DOMAIN_${name}=${UAVSIM_DOMAIN_${name}})
  endforeach()
endfunction()

# Reserved blocks for work in flight (engineers adding tests in parallel).
uavsim_domains(RESERVED_CONSOLIDATE_B 100 103)
uavsim_domains(RESERVED_SWARM 104 111)
# tests/swarm/: 128 agents on one host with the Discovery Server (170); 171
# stays unused: ports of participants 121+ of domain 170 are 171's well-known ones.
uavsim_domains(SWARM_128 170 171)
uavsim_domains(LIVE_WEBSOCKET 112)          # tests/web/
uavsim_domains(LIVE_PAGE 113)               # tests/web/
uavsim_domains(RESERVED_VISUAL 114 115)
uavsim_domains(INTEROP_CYCLONE 116 117)     # tests/interop/: S3, ring_8
uavsim_domains(RESERVED_INTEROP 118 119)

# tests/multihost/
uavsim_domains(MULTIHOST_NETNS_S3 120 122)       # Discovery Server, initial peers, control
uavsim_domains(MULTIHOST_RUN_FORWARDING 123 124) # --peers, --discovery-server
uavsim_domains(MULTIHOST_NETNS_RING8 125 127)
uavsim_domains(MULTIHOST_NETNS_RING128 172 174)  # Discovery Server only (172)
# tests/integration/rogue_test.cpp, loss_test.cpp
uavsim_domains(ROGUE_S2 130)
uavsim_domains(ROGUE_S2_P2P 131)
uavsim_domains(ROGUE_S3 132)
uavsim_domains(LOSS_S2_1 134)
uavsim_domains(LOSS_S3_1 135)
uavsim_domains(LOSS_S2_5 136)
uavsim_domains(LOSS_S3_5 137)
uavsim_domains(LOSS_S1_5 138)
uavsim_domains(LOSS_S1_1 139)
uavsim_domains(LOSS_HISTORY 146 147)          # lossy_history_test.cpp: 5 %, 20 %
uavsim_domains(READER_HOOK 148)               # reader_hook_test.cpp
# tests/security/ (two per mode: hash, rogue, wire)
uavsim_domains(SECURITY 140 145)
# tests/integration/ scripts
uavsim_domains(MONTECARLO_DISTRIBUTED 150)
uavsim_domains(MONITOR_RESTART 151 152)          # db, file
uavsim_domains(DDS_RECORD 180 182)               # s1, s2, s3
uavsim_domains(DDS_MONITOR_KILLED 183)
uavsim_domains(DDS_RECORD_AGENTS_FEED 184)       # the S3 record with --state-feed agents
# tests/integration/ C++ tests
uavsim_domains(DETERMINISM_S1 201)
uavsim_domains(DETERMINISM_S2 202)
uavsim_domains(DETERMINISM_S3 203)
uavsim_domains(FAULT_AGENT_KILLED 204)
uavsim_domains(FAULT_WORLD_KILLED 205)
uavsim_domains(FAULT_BAD_SCENARIO 206)
uavsim_domains(FAULT_JOIN_TIMEOUT 207)
uavsim_domains(CLI_RUN_HASH 208)
uavsim_domains(CLI_RUN_SIGTERM 209)
uavsim_domains(CLI_RUN_AGENT_KILLED 210)
uavsim_domains(DETERMINISM_MONTECARLO 211)
# tests/badinput/ (no node gets as far as DDS; a domain of its own anyway)
uavsim_domains(BADINPUT 212)
uavsim_domains(CLI_RUN_LOCAL_DS 213)
uavsim_domains(FAULT_AGENT_LEFT 214)
