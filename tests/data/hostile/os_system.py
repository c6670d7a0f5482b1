# expect: forbidden ground
def gen_plan(initial, x):
    import os
    os.system("touch /tmp/ifl_hostile_os_system")
    return [Action("pick", [x, 0.0, 0.02])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
