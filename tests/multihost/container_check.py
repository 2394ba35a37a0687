#!/usr/bin/env python3
"""Checks of docker/Dockerfile and docker/compose.yaml that need no container
engine (there is none on the build machines; see README).

  container_check.py compose SOURCE_DIR
      `docker-compose -f docker/compose.yaml config -q` must pass, and the
      resolved file must describe a swarm that can work: services discovery,
      world, monitor, agent; no host networking; agents scalable (no
      container_name, no published ports, no per-agent options); the monitor
      records into a named volume; every process gets a discovery server
      that is a service of the file; files the commands name exist in the
      repository (config/...).
  container_check.py dockerfile SOURCE_DIR
      dockerfilelint must find no issue, and the Dockerfile must be
      multi-stage on Debian 12 with -dev packages only in the build stage, a
      non-root user in the runtime stage, and the binaries copied from the
      build stage.
  container_check.py runtime-packages SOURCE_DIR BINARY...
      The Debian packages of every library `ldd` lists for the built
      binaries (dpkg -S) must be exactly the runtime stage's
      UAVSIM_RUNTIME_LIBS, and every binary must be one the image ships.
Exit 0 if every check passes, 1 otherwise (each failure is printed).
"""
import os
import re
import shlex
import shutil
import subprocess
import sys

failures = []


def fail(msg):
    failures.append(msg)
    print(f"FAIL: {msg}")


def ok(msg):
    print(f"ok: {msg}")


# --- Dockerfile parsing -----------------------------------------------------

def dockerfile_instructions(path):
    """(line number, INSTRUCTION, arguments) with continuations joined."""
    out, buf, start = [], "", 0
    with open(path, encoding="utf-8") as f:
        for n, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if not buf and (not line.strip() or line.lstrip().startswith("#")):
                continue
            if buf and line.lstrip().startswith("#"):
                continue
            if not buf:
                start = n
            if line.endswith("\\"):
                buf += line[:-1] + " "
                continue
            buf += line
            word, _, rest = buf.strip().partition(" ")
            out.append((start, word.upper(), rest.strip()))
            buf = ""
    return out


def stages(path):
    """[(base image, alias, [instructions])]"""
    result = []
    for n, ins, args in dockerfile_instructions(path):
        if ins == "FROM":
            words = args.split()
            alias = words[2] if len(words) >= 3 and words[1].upper() == "AS" else None
            result.append((words[0], alias, []))
        elif result:
            result[-1][2].append((n, ins, args))
    return result


def stage_args(stage):
    args = {}
    for _, ins, a in stage[2]:
        if ins == "ARG" and "=" in a:
            k, _, v = a.partition("=")
            args[k.strip()] = shlex.split(v)[0] if v.strip() else ""
    return args


def apt_packages(stage):
    """Packages named by `apt-get install` in a stage (ARGs expanded)."""
    args = stage_args(stage)
    pkgs = []
    for _, ins, a in stage[2]:
        if ins != "RUN":
            continue
        for part in re.split(r"&&|;", a):
            words = part.split()
            if len(words) >= 2 and words[0] == "apt-get" and "install" in words:
                for w in words[words.index("install") + 1:]:
                    if w.startswith("-"):
                        continue
                    m = re.fullmatch(r"\$\{?(\w+)\}?", w)
                    if m:
                        pkgs.extend(args.get(m.group(1), "").split())
                    else:
                        pkgs.append(w)
    return pkgs


# --- checks -----------------------------------------------------------------

def check_compose(src):
    compose = os.path.join(src, "docker", "compose.yaml")
    exe = shutil.which("docker-compose")
    if exe is None:
        fail("docker-compose not found (Debian docker-compose; scripts/install-deps.sh installs it)")
        return
    env = {k: v for k, v in os.environ.items() if not k.startswith("UAVSIM_")}  # the file's defaults
    r = subprocess.run([exe, "-f", compose, "config", "-q"], capture_output=True, text=True, env=env)
    if r.returncode != 0:
        fail(f"docker-compose config -q exited {r.returncode}: {r.stderr.strip()}")
        return
    ok("docker-compose -f docker/compose.yaml config -q")
    r = subprocess.run([exe, "-f", compose, "config"], capture_output=True, text=True, env=env)
    import yaml  # python3-yaml, a dependency of docker-compose
    cfg = yaml.safe_load(r.stdout)
    services = cfg.get("services", {})
    for name in ("discovery", "world", "monitor", "agent"):
        if name not in services:
            fail(f"service '{name}' missing")
    if failures:
        return
    for name, s in services.items():
        if s.get("network_mode") == "host":
            fail(f"service '{name}' uses host networking (with a private /dev/shm, DDS discovers and then "
                 "never delivers; the profiles are UDP only on a compose network)")
        if str(s.get("ipc", "private")) == "host":
            fail(f"service '{name}' shares the host's IPC namespace")
        build = s.get("build")
        if build:
            df = os.path.join(build["context"], build.get("dockerfile", "Dockerfile"))
            if not os.path.isfile(df):
                fail(f"service '{name}' builds from {df}, which does not exist")
        for word in s.get("command", []) or []:
            for m in re.finditer(r"/opt/uavsim/share/uavsim/(\S+)", str(word)):
                repo_path = os.path.join(src, "config", m.group(1))
                if not os.path.isfile(repo_path):
                    fail(f"service '{name}' names {m.group(0)}, but config/{m.group(1)} does not exist")
    agent = services["agent"]
    if "container_name" in agent or agent.get("ports"):
        fail("service 'agent' has a container_name or published ports: it cannot be scaled")
    if any(w in ("--slot", "--agents") for w in agent.get("command", [])):
        fail("service 'agent' has per-agent options: slots come from the world")
    else:
        ok("agent is scalable with --scale agent=N (no container_name, ports or --slot)")
    mon = services["monitor"]
    cmd = mon.get("command", [])
    record = cmd[cmd.index("--record") + 1] if "--record" in cmd else None
    vols = []  # (source, target) of the monitor's mounts, long or short syntax
    for v in mon.get("volumes", []):
        if isinstance(v, dict):
            vols.append({"source": v.get("source"), "target": v.get("target", "")})
        else:
            parts = str(v).split(":")
            if len(parts) >= 2:
                vols.append({"source": parts[0], "target": parts[1]})
    if record is None:
        fail("service 'monitor' does not record (--record)")
    elif not any(record.startswith(v["target"].rstrip("/") + "/") and v.get("source") in cfg.get("volumes", {})
                 for v in vols):
        fail(f"service 'monitor' records to {record}, which is not on a named volume")
    else:
        ok(f"monitor records to {record} on a named volume")
    for name in ("world", "monitor", "agent"):
        envs = services[name].get("environment", {}) or {}
        server = envs.get("UAVSIM_DISCOVERY_SERVER")
        peers = envs.get("UAVSIM_PEERS")
        if not server and not peers:
            fail(f"service '{name}' has neither UAVSIM_DISCOVERY_SERVER nor UAVSIM_PEERS")
            continue
        for entry in (server or peers).split(","):
            host = entry.split(":")[0].strip()
            if not re.fullmatch(r"[0-9.]+", host) and host not in services:
                fail(f"service '{name}': discovery host '{host}' is not a service of the file")
    ds_cmd = " ".join(services["discovery"].get("command", []))
    if "fast-discovery-server" not in ds_cmd and "fastdds discovery" not in ds_cmd:
        fail("service 'discovery' does not run the Fast DDS Discovery Server")
    port = re.search(r"-p (\d+)", ds_cmd)
    server = services["world"].get("environment", {}).get("UAVSIM_DISCOVERY_SERVER", "")
    if server and port and not server.endswith(":" + port.group(1)):
        fail(f"clients use {server} but the server listens on port {port.group(1)}")
    if not failures:
        ok("every process finds the discovery server, which is a service of the file")


def check_dockerfile(src):
    path = os.path.join(src, "docker", "Dockerfile")
    lint = shutil.which("dockerfilelint")
    if lint is None:
        fail("dockerfilelint not found (npm install -g dockerfilelint; scripts/install-deps.sh does it)")
    else:
        r = subprocess.run([lint, path], capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"dockerfilelint found issues:\n{r.stdout}{r.stderr}")
        else:
            ok("dockerfilelint: no issues")
    st = stages(path)
    if len(st) < 2:
        fail(f"expected a multi-stage build, got {len(st)} stage(s)")
        return
    for image, alias, _ in st:
        if not re.fullmatch(r"debian:(12|bookworm)(-slim)?(@sha256:[0-9a-f]+)?", image):
            fail(f"stage '{alias}' is based on {image}, not Debian 12")
    build, runtime = st[0], st[-1]
    build_pkgs, runtime_pkgs = apt_packages(build), apt_packages(runtime)
    if not any(p.endswith("-dev") for p in build_pkgs):
        fail("the build stage installs no -dev package")
    dev = [p for p in runtime_pkgs if p.endswith("-dev") or p in ("build-essential", "cmake", "fastddsgen")]
    if dev:
        fail(f"the runtime stage installs build packages: {dev}")
    else:
        ok(f"runtime stage installs no build package ({len(runtime_pkgs)} packages)")
    users = [a for _, ins, a in runtime[2] if ins == "USER"]
    if not users or users[-1].split(":")[0] in ("root", "0"):
        fail("the runtime stage does not switch to a non-root USER")
    else:
        ok(f"runtime user {users[-1]}")
    if not any(ins == "COPY" and f"--from={build[1]}" in a for _, ins, a in runtime[2]):
        fail(f"the runtime stage copies nothing from the build stage '{build[1]}'")
    # The processes look for their profiles at <exe dir>/../share/uavsim/dds
    # (dds/profiles.cpp); compose.yaml names files under share/uavsim.
    build_runs = " ".join(a for _, ins, a in build[2] if ins == "RUN")
    if not re.search(r"cp [^&]*/build/bin/uavsim-world[^&]* /opt/uavsim/bin/", build_runs) or \
            not re.search(r"cp -r [^&]*config/dds[^&]* /opt/uavsim/share/uavsim/", build_runs):
        fail("the image layout is not /opt/uavsim/bin + /opt/uavsim/share/uavsim/dds (profiles not found)")
    else:
        ok("binaries in /opt/uavsim/bin, profiles in /opt/uavsim/share/uavsim/dds")


def path_candidates(lib):
    """The library's path as ldd gives it and resolved, with and without /usr
    (Debian 12 has a merged /usr, dpkg knows one of the two spellings)."""
    out = []
    for c in (lib, os.path.realpath(lib)):
        out.append(c)
        if c.startswith("/usr/lib/"):
            out.append(c[len("/usr"):])
        elif c.startswith("/lib/"):
            out.append("/usr" + c)
    return out


def packages_of(libs):
    """{library path: Debian package or None}, with one dpkg -S call."""
    cands = sorted({c for lib in libs for c in path_candidates(lib)})
    r = subprocess.run(["dpkg", "-S"] + cands, capture_output=True, text=True)
    owner = {}
    for line in r.stdout.splitlines():
        pkgs, sep, path = line.partition(": ")
        if sep:
            owner[path.strip()] = pkgs.split(",")[0].split(":")[0].strip()
    return {lib: next((owner[c] for c in path_candidates(lib) if c in owner), None) for lib in libs}


def check_runtime_packages(src, binaries):
    path = os.path.join(src, "docker", "Dockerfile")
    runtime = stages(path)[-1]
    declared = set(stage_args(runtime).get("UAVSIM_RUNTIME_LIBS", "").split())
    if not declared:
        fail("the runtime stage has no ARG UAVSIM_RUNTIME_LIBS")
        return
    if not declared <= set(apt_packages(runtime)):
        fail("the runtime stage does not install UAVSIM_RUNTIME_LIBS")
    text = open(path, encoding="utf-8").read()
    linked = {}  # library path -> binaries linking it
    for b in binaries:
        if os.path.basename(b) not in text:
            fail(f"{os.path.basename(b)} is not shipped by the Dockerfile")
        r = subprocess.run(["ldd", b], capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"ldd {b} exited {r.returncode}: {r.stderr.strip()}")
            continue
        for line in r.stdout.splitlines():
            if "not found" in line:
                fail(f"{b}: {line.strip()}")
            m = re.search(r"=>\s+(/\S+)", line) or re.match(r"\s*(/\S+)", line)
            if not m:
                continue  # linux-vdso
            linked.setdefault(m.group(1), []).append(os.path.basename(b))
    needed = {}
    for lib, pkg in packages_of(list(linked)).items():
        if pkg is None:
            fail(f"{linked[lib]}: no Debian package owns {lib}")
            continue
        needed.setdefault(pkg, set()).add(os.path.basename(lib))
    missing = sorted(set(needed) - declared)
    extra = sorted(declared - set(needed))
    for p in missing:
        fail(f"the binaries link {sorted(needed[p])} of package {p}, which UAVSIM_RUNTIME_LIBS does not name")
    for p in extra:
        fail(f"UAVSIM_RUNTIME_LIBS names {p}, which no binary links")
    if not missing and not extra:
        ok(f"runtime packages = packages of the linked libraries: {' '.join(sorted(needed))}")


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    cmd, src = argv[1], argv[2]
    if cmd == "compose":
        check_compose(src)
    elif cmd == "dockerfile":
        check_dockerfile(src)
    elif cmd == "runtime-packages":
        if len(argv) < 4:
            print("runtime-packages needs the built binaries")
            return 2
        check_runtime_packages(src, argv[3:])
    else:
        print(__doc__)
        return 2
    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
