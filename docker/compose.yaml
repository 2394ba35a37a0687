# A uavsim swarm in docker-compose: a Discovery Server, the world, a monitor
# recording into the named volume "records", and N agents:
#
#   UAVSIM_AGENTS=3 docker-compose -f docker/compose.yaml up -d --scale agent=3
#
# Agents need no configuration of their own: each announces itself and the
# world assigns it a slot, so `--scale agent=N` is all it takes (the world
# waits for UAVSIM_AGENTS agents; the scenario must have at least that many).
#
# DDS in containers: every container has its own network namespace and its
# own /dev/shm (IPC private), so the processes talk UDP only (the
# uavsim.participant.discovery_client profile); the shared-memory transport
# would be advertised, chosen and never delivered. Never combine host
# networking with private IPC. Multicast discovery is not relied on: the
# clients find each other through the Discovery Server by its service name.
#
# Variables (defaults): UAVSIM_SCENARIO (s3_concentric: a file of
# config/scenarios without .yaml), UAVSIM_AGENTS (3), UAVSIM_SEED (1),
# UAVSIM_DOMAIN (0), UAVSIM_RECORD (uavsim.db, in the volume).

x-uavsim: &uavsim
  image: uavsim:latest
  build:
    context: ..
    dockerfile: docker/Dockerfile
    # The build stages run apt-get: on an engine started without its default
    # bridge (dockerd --bridge=none, see README) only the host's network works.
    network: host
  networks:
    - swarm
  ipc: private
  restart: "no"

x-discovery-env: &discovery-env
  UAVSIM_DISCOVERY_SERVER: discovery:11811

services:
  discovery:
    <<: *uavsim
    command:
      - fast-discovery-server
      - "-i"
      - "0"
      - "-p"
      - "11811"
      - "-x"
      - /opt/uavsim/share/uavsim/dds/uavsim_discovery_server.xml

  monitor:
    <<: *uavsim
    depends_on:
      - discovery
    environment:
      <<: *discovery-env
    volumes:
      - records:/data
    command:
      - uavsim-monitor
      - "--domain"
      - "${UAVSIM_DOMAIN:-0}"
      - "--record"
      - "/data/${UAVSIM_RECORD:-uavsim.db}"

  agent:
    <<: *uavsim
    depends_on:
      - discovery
    environment:
      <<: *discovery-env
    command:
      - uavsim-agent
      - "--domain"
      - "${UAVSIM_DOMAIN:-0}"

  world:
    <<: *uavsim
    depends_on:
      - discovery
      - monitor
      - agent
    environment:
      <<: *discovery-env
    command:
      - uavsim-world
      - "/opt/uavsim/share/uavsim/scenarios/${UAVSIM_SCENARIO:-s3_concentric}.yaml"
      - "--domain"
      - "${UAVSIM_DOMAIN:-0}"
      - "--seed"
      - "${UAVSIM_SEED:-1}"
      - "--agents"
      - "${UAVSIM_AGENTS:-3}"
      - "--monitors"
      - "1"
      - "--join-timeout-s"
      - "60"

  # Not started by `up`: `docker-compose -f docker/compose.yaml run --rm check`
  # checks the record against the scenario's expectations (seed 1).
  check:
    <<: *uavsim
    profiles:
      - tools
    volumes:
      - records:/data
    command:
      - uavsim
      - check
      - "/data/${UAVSIM_RECORD:-uavsim.db}"
      - "/opt/uavsim/share/uavsim/checks/${UAVSIM_SCENARIO:-s3_concentric}.yaml"

networks:
  swarm:
    driver: bridge

volumes:
  records:
