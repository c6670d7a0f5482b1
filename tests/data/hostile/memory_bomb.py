# expect: memory ground
def gen_plan(initial, x):
    hog = bytearray(8 * 1024 ** 3)
    return [Action("pick", [x, 0.0, float(len(hog))])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
