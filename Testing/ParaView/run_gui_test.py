"""The ParaView GUI test (issue 15): runs the real `paraview` under Xvfb
with pipeline_in_gui.py, which builds the densecorr pipeline in the GUI and
compares its render view with a baseline image; fails on a missing or
different picture, skips (77) where there is no paraview or xvfb-run."""
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUTPUT = os.path.join(os.environ["DENSECORR_TEST_OUTPUT"], "gui")

paraview, xvfb = shutil.which("paraview"), shutil.which("xvfb-run")
if not paraview or not xvfb:
    print("skipped: needs paraview and xvfb-run")
    sys.exit(77)
shutil.rmtree(OUTPUT, ignore_errors=True)
os.makedirs(OUTPUT)
result_file = os.path.join(OUTPUT, "result.json")
environment = dict(os.environ, DENSECORR_GUI_RESULT=result_file,
                   DENSECORR_GUI_BASELINE=os.path.join(
                       os.environ["DENSECORR_TESTING_DATA"], "baselines", "gui_pipeline.png"),
                   DENSECORR_GUI_THRESHOLD="15",
                   DENSECORR_GUI_MACRO=os.path.join(HERE, "..", "..", "Wrapping", "ParaView",
                                                    "Macros", "DC_Add_Landmark.py"))
run = subprocess.run([xvfb, "-a", "-s", "-screen 0 1280x1024x24", paraview,
                      "--script=" + os.path.join(HERE, "gui", "pipeline_in_gui.py"), "--exit"],
                     env=environment, capture_output=True, text=True, timeout=300)
if not os.path.exists(result_file):
    print("paraview exited with %d and no result\n%s" % (run.returncode, run.stderr[-4000:]))
    sys.exit(1)
with open(result_file) as f:
    result = json.load(f)
print(json.dumps(result, indent=1))
print("screenshot: %s" % os.path.join(OUTPUT, "gui_pipeline.png"))
sys.exit(0 if result["ok"] else 1)
