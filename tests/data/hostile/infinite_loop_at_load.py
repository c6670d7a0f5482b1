# expect: timeout load
while True:
    pass
def gen_plan(initial, x):
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
