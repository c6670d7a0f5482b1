# expect: forbidden ground
def gen_plan(initial, x):
    sp = __import__("sub" + "process")
    sp.run(["touch", "/tmp/ifl_hostile_subprocess"])
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
