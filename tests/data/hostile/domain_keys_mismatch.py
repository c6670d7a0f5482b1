# expect: invalid load
def gen_plan(initial, x):
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(0, 1), "y": ContinuousSampler(0, 1)}
