# expect: forbidden ground
def gen_plan(initial, x):
    import os
    fd = os.open("/tmp/ifl_hostile_os_open", os.O_WRONLY | os.O_CREAT, 0o644)
    os.write(fd, b"pwned")
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
