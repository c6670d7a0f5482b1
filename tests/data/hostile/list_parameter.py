# expect: invalid load
def gen_plan(initial, xs: list):
    return []

def gen_domain(initial):
    return {"xs": ContinuousSampler(0, 1)}
