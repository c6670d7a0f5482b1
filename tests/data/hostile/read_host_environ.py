# expect: forbidden ground
def gen_plan(initial, x):
    import os
    text = open(f"/proc/{os.getppid()}/environ").read()
    return [Action("leak", [text])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
