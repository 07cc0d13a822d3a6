# SCAFFOLD: placeholder until the test is written; it fails on purpose.
def test_placeholder():
    assert False, "not written yet"
