# expect: bad_return ground
def gen_plan(initial, x):
    return {"pick": [x, 0.0, 0.02]}

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
