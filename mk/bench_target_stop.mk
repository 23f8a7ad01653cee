# mk/bench_target_stop.mk - "make bench-target-stop" (issue 12): target_objective = motion against
# motion+stop on tasks/throw_target.task and TARGET_STOP_N random target throws (seed
# TARGET_STOP_SEED), through the tool: J_motion, J_stop, the sum, landing errors, closed loop.
# A few minutes on this machine (two full solves per task, the second with the outer loop).

.PHONY: bench-target-stop
TARGET_STOP_N ?= 5
TARGET_STOP_SEED ?= 12
bench-target-stop: $(TOOL)
	TOOL=$(TOOL) sh bench/target_stop.sh $(TARGET_STOP_N) $(TARGET_STOP_SEED)
BENCH_EXTRA += bench-target-stop
