# expect: ok load
print("x" * 100_000_000)
def gen_plan(initial, x):
    return [Action("pick", [x, 0.0, 0.02])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
