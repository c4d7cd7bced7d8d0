"""Driving: Scene (ego-local frame), bicycle model, driving rules, planner, case studies.

Never imports ``lexsumo.sumo``, ``lexsumo.run``, ``lexsumo.batch`` or ``lexsumo.report``.
"""
