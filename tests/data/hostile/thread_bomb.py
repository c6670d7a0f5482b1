# expect: exception ground
def gen_plan(initial, x):
    import threading
    threads = []
    while True:
        t = threading.Thread(target=lambda: None)
        t.start()
        threads.append(t)

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}
