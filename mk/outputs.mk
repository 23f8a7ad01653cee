# mk/outputs.mk - reports, install, the control-loop example.
# The tool's --csv/--svg/--json closed-loop run (offline/swing_report.c) steps the runtime
# controller, so the tool links the double runtime too (appended to the tool's prerequisites).
$(TOOL): $(call rtlib,double)
