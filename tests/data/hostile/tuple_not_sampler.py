# expect: bad_return load
def gen_plan(initial, x):
    return []

def gen_domain(initial):
    return {"x": (0.0, 1.0)}
