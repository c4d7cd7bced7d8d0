"""Reports: read run directories through ``lexsumo.schema``, statistics, plots, HTML.

Never imports ``lexsumo.sumo`` or ``lexsumo.run``.
"""
