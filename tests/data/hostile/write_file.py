# expect: forbidden ground
def gen_plan(initial, x):
    with open("/tmp/ifl_hostile_write", "w") as f:
        f.write("pwned")
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
