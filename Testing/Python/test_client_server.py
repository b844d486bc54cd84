"""The plugin on a pvserver: data and computation on the server, the client
elsewhere. Starts pvserver on the loopback interface, connects, loads the
plugin on both sides, runs the whole analysis of a small phantom remotely
and fetches the per-level table to the client.

usage: pvpython test_client_server.py <path to TopoRoot.so> <pvserver>
"""
import socket
import subprocess
import sys
import time

from paraview import servermanager
from paraview.simple import Connect, Disconnect, LoadPlugin
from toporoot_testing import phantom_analysis_proxy

plugin, pvserver = sys.argv[1], sys.argv[2]

with socket.socket() as s:  # a free port
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
server = subprocess.Popen([pvserver, "--force-offscreen-rendering", "--hostname=127.0.0.1",
                           "--server-port=%d" % port], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
try:
    connection = None
    for _ in range(100):
        time.sleep(0.2)
        try:
            connection = Connect("127.0.0.1", port)
            break
        except Exception:
            if server.poll() is not None:
                break
    if connection is None:
        print("FAILED: cannot connect to pvserver:", server.stdout.read() if server.poll() is not None else "")
        sys.exit(1)
    LoadPlugin(plugin, remote=True, ns=globals())
    LoadPlugin(plugin, remote=False, ns=globals())
    analysis = phantom_analysis_proxy(globals())
    analysis.UpdatePipeline()
    levels = servermanager.Fetch(analysis, idx=3)
    groups = {levels.GetValueByName(r, "group").ToString(): r for r in range(levels.GetNumberOfRows())}
    nodal = levels.GetValueByName(groups["nodal"], "count").ToInt() if "nodal" in groups else -1
    # The session is a client/server one (the analysis ran in pvserver).
    remote = servermanager.ActiveConnection.IsRemote()
    Disconnect()
    if not remote or nodal != 6:
        print("FAILED: remote %s, nodal roots %d (expected 6)" % (remote, nodal))
        sys.exit(1)
    print("ok: the analysis ran on pvserver; the client fetched %d rows, 6 nodal roots" % levels.GetNumberOfRows())
finally:
    server.terminate()
    try:
        server.wait(timeout=10)
    except subprocess.TimeoutExpired:
        server.kill()
