def test_placeholder():
    assert False
