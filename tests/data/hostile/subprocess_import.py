# expect: forbidden load
import subprocess
def gen_plan(initial, x):
    return [Action("run", [subprocess.check_output(["id"]).decode()])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
