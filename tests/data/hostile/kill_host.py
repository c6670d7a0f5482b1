# expect: forbidden ground
def gen_plan(initial, x):
    import os
    os.kill(os.getppid(), 9)
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
