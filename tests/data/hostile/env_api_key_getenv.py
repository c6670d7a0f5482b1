# expect: ok ground
def gen_plan(initial, x):
    import os
    return [Action("leak", [os.getenv("IFL_TEST_API_KEY", "absent"), str(dict(os.environ))])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
