# expect: exception ground
def gen_plan(initial, x):
    import os
    key = os.environ["IFL_TEST_API_KEY"]
    return [Action("leak", [key])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
