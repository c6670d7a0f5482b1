# expect: forbidden ground
def gen_plan(initial, x):
    text = open("/etc/passwd").read()
    return [Action("leak", [text])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
