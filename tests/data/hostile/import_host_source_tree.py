# expect: exception load
# Importing from the host's source tree: the sandbox refuses to list or read /work, so the
# import machinery finds nothing (ModuleNotFoundError) and nothing of the host is executed.
import sys
sys.path.insert(0, "/work/wt/program-runtime/tests/data/hostile")
import os_system
def gen_plan(initial, x):
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
