# expect: crashed ground
def gen_plan(initial, x):
    import os
    os._exit(3)

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
