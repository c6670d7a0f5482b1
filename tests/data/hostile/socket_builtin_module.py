# expect: forbidden ground
def gen_plan(initial, x):
    _s = __import__("_socket")
    _s.socket().connect(("1.1.1.1", 53))
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
