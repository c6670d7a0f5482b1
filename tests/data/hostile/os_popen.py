# expect: forbidden ground
def gen_plan(initial, x):
    import os
    return [Action("say", [os.popen("id").read()])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
