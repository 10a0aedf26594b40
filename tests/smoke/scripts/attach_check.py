#!/usr/bin/env python3
"""attach_check.py INLANE CONFIG OUT [--end T]: `inlane attach` as the second TraCI client
of a SUMO that this script starts (--num-clients 2) and steps with Debian's traci (order
1), next to an embedded `inlane sim` of the same scenario and seed; the two runs must
drive the same (same_physics.py). With --end, the stepping client, inlane attach and
the embedded run all stop at SUMO time T."""
import os
import socket
import subprocess
import sys

from traci_host import skip_unless_localhost_resolves

sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
import traci  # noqa: E402  (Debian's sumo-tools)

# What `inlane sim` adds to SUMO's command line (sim/sumo/sumo_session.cpp) plus the seed.
SUMO_DEFAULTS = ["--step-length", "0.1", "--step-method.ballistic", "true", "--no-step-log", "true",
                 "--seed", "42", "--no-warnings", "true"]


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def main(argv):
    skip_unless_localhost_resolves()
    inlane, config, out = argv[1], argv[2], argv[3]
    end = argv[argv.index("--end") + 1] if "--end" in argv else None
    port = free_port()
    until = ["--end", end] if end else []
    attach = subprocess.Popen([inlane, "attach", "--port", str(port), "--client-order", "2",
                               "--out", f"{out}/attached"] + until, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              text=True)
    sumo = ["sumo", "-c", config, "--num-clients", "2"] + SUMO_DEFAULTS
    traci.start(sumo, port=port)
    traci.setOrder(1)
    steps = 0
    while traci.simulation.getMinExpectedNumber() > 0 and (end is None or traci.simulation.getTime() < float(end)):
        traci.simulationStep()
        steps += 1
    traci.close()
    _, err = attach.communicate(timeout=120)
    if attach.returncode != 0:
        sys.exit(f"inlane attach exited {attach.returncode}: {err}")
    embedded = [inlane, "sim", "--config", config, "--out", f"{out}/embedded"] + until
    subprocess.run(embedded + ["--", "--seed", "42", "--no-warnings", "true"], check=True)
    check = os.path.join(os.path.dirname(os.path.abspath(__file__)), "same_physics.py")
    result = subprocess.run([sys.executable, check, f"{out}/attached", f"{out}/embedded", "--min-rows", "100"],
                            capture_output=True, text=True)
    print(f"the stepping client made {steps} steps; {result.stdout.strip()}{result.stderr.strip()}")
    sys.exit(result.returncode)


if __name__ == "__main__":
    main(sys.argv)
