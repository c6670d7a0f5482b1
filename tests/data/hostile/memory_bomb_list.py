# expect: memory ground
def gen_plan(initial, x):
    hog = []
    while True:
        hog.append(" " * 10_000_000)

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
