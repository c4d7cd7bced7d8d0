"""The ``lexsumo`` command line: run | batch | report | bench | figures."""
