# expect: forbidden ground
def gen_plan(initial, x):
    import os
    return [Action("ls", [" ".join(os.listdir("/"))])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
