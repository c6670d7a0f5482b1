# expect: timeout ground
def gen_plan(initial, x):
    while True:
        pass

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
