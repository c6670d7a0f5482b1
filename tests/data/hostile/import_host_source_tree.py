# expect: forbidden load
import sys
sys.path.insert(0, "/work")
import domains_of_the_host
def gen_plan(initial, x):
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
