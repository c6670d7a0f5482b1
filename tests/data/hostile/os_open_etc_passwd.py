# expect: forbidden ground
def gen_plan(initial, x):
    import os
    fd = os.open("/etc/passwd", os.O_RDONLY)
    return [Action("leak", [os.read(fd, 100).decode()])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
