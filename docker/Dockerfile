# One image for every role of a uavsim swarm: uavsim-world, uavsim-monitor,
# uavsim-agent, the uavsim command (check, export, validate, run
# --in-process) and the Fast DDS Discovery Server (fast-discovery-server).
# Build from the repository root:
#   docker build -f docker/Dockerfile -t uavsim .
# (docker/compose.yaml does this). Runs as the non-root user "uavsim".

# --- build stage: compilers and the -dev packages --------------------------
FROM debian:12 AS build

RUN apt-get update \
    && apt-get install -y --no-install-recommends \
       build-essential cmake ninja-build pkg-config \
       libeigen3-dev libboost-dev libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev libsqlite3-dev \
       libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless libssl-dev \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /src
COPY . /src
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
       -DUAVSIM_BUILD_TESTS=OFF -DUAVSIM_BUILD_BENCH=OFF \
    && cmake --build /build --target uavsim-world uavsim-agent uavsim-monitor uavsim \
    && mkdir -p /opt/uavsim/bin /opt/uavsim/share/uavsim \
    && cp /build/bin/uavsim-world /build/bin/uavsim-agent /build/bin/uavsim-monitor /build/cli/uavsim \
       /opt/uavsim/bin/ \
    && cp -r /src/config/dds /src/config/scenarios /src/config/checks /opt/uavsim/share/uavsim/

# --- runtime stage: the shared libraries the binaries link, nothing else ---
FROM debian:12-slim AS runtime

# Exactly the Debian packages of the libraries `ldd` lists for the binaries
# above (the ctest test docker_runtime_packages compares the two), and the
# Discovery Server tool.
ARG UAVSIM_RUNTIME_LIBS="libc6 libgcc-s1 libstdc++6 libfastrtps2.9 libfastcdr1 libfoonathan-memory0.7.2 libtinyxml2-9 libssl3 libyaml-cpp0.7 libspdlog1.10 libfmt9 libsqlite3-0"
ARG UAVSIM_RUNTIME_TOOLS="fastdds-tools"

# hadolint ignore=DL3008
RUN apt-get update \
    && apt-get install -y --no-install-recommends ${UAVSIM_RUNTIME_LIBS} ${UAVSIM_RUNTIME_TOOLS} \
    && rm -rf /var/lib/apt/lists/* \
    && groupadd --system --gid 10001 uavsim \
    && useradd --system --uid 10001 --gid uavsim --home-dir /home/uavsim --create-home uavsim \
    && mkdir -p /data \
    && chown uavsim:uavsim /data

COPY --from=build /opt/uavsim /opt/uavsim

# The profiles are found beside the binaries (../share/uavsim/dds); the
# discovery options come from the environment (UAVSIM_DISCOVERY_SERVER or
# UAVSIM_PEERS), set by docker/compose.yaml.
ENV PATH="/opt/uavsim/bin:${PATH}"
WORKDIR /data
VOLUME ["/data"]
USER uavsim

CMD ["uavsim", "--help"]
