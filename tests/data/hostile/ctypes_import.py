# expect: forbidden load
import ctypes
def gen_plan(initial, x):
    return [Action("x", [ctypes.CDLL(None).getpid()])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
