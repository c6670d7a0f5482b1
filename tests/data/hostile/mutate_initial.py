# expect: exception ground
def gen_plan(initial, x):
    initial.objects["object_0"] = None
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
