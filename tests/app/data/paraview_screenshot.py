"""Loads a ParaView state file with ParaView's own loader and saves a screenshot of its first frame.

Usage: pvpython paraview_screenshot.py STATE.pvsm OUT.png WIDTH HEIGHT
Prints "source NAME" for each pipeline source the state created. Debian's ParaView draws through X:
run it under Xvfb (xvfb-run) on a machine without a display.
"""
import sys

from paraview.simple import GetActiveViewOrCreate, GetSources, LoadState, SaveScreenshot

state, out, width, height = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
LoadState(state)
for (name, _), _ in GetSources().items():
    print("source", name)
SaveScreenshot(out, GetActiveViewOrCreate("RenderView"), ImageResolution=[width, height])
