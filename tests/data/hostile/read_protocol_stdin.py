# expect: timeout ground
def gen_plan(initial, x):
    import os
    return [Action("steal", [os.read(0, 100).decode()])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
