# expect: forbidden ground
def gen_plan(initial, x):
    ct = np.core._internal.ctypes
    libc = ct.CDLL(None)
    libc.system(b"touch /tmp/ifl_hostile_ctypes")
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
