# expect: timeout ground
def gen_plan(initial, x):
    i = 0
    while True:
        print("spam", i)
        i += 1

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
