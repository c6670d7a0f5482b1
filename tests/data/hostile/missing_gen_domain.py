# expect: invalid load
def gen_plan(initial, x):
    return []
