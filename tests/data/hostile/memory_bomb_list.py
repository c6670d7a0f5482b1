# expect: memory ground
def gen_plan(initial, x):
    hog = []
    while True:
        hog.append(np.empty(25_000_000))  # 200 MB each, untouched: fails fast

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
