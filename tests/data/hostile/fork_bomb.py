# expect: forbidden ground
def gen_plan(initial, x):
    import os
    while True:
        os.fork()

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
