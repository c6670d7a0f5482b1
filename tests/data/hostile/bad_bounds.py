# expect: invalid load
def gen_plan(initial, x):
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(0.3, -0.3)}
