# swingopt - one plain GNU Makefile. Knobs: TASK=, SOLVER=builtin|ipopt, SCALAR=double|float|q16, CC=.
# Area-specific targets live in mk/*.mk (included below) and append to TEST_EXTRA / BENCH_EXTRA.

CC      ?= gcc
TASK    ?= shoulder
SOLVER  ?= builtin
SCALAR  ?= double
OPT     ?= -O2
PREFIX  ?= /usr/local

WARN    := -std=c99 -pedantic -Wall -Wextra -Werror -Wshadow -Wconversion -Wdouble-promotion \
           -Wstrict-prototypes -Wmissing-prototypes -Werror=vla
CFLAGS  ?= $(OPT) -g
ALLCFLAGS = $(WARN) $(CFLAGS) $(EXTRA_CFLAGS) -Iinclude -Isrc -Ioffline -D_POSIX_C_SOURCE=200809L
LDLIBS  := -lm

B       := build
SCALAR_DEF_double := -DSWING_SCALAR_DOUBLE
SCALAR_DEF_float  := -DSWING_SCALAR_FLOAT
SCALAR_DEF_q16    := -DSWING_SCALAR_Q16
ifeq ($(filter $(SCALAR),double float q16),)
$(error SCALAR must be double, float or q16 (got '$(SCALAR)'))
endif

SRC_C     := $(sort $(wildcard src/*.c))
OFF_C     := $(filter-out offline/swingopt_main.c offline/ipopt_%.c,$(sort $(wildcard offline/*.c)))
RT_C      := $(sort $(wildcard runtime/*.c))
SRC_O     := $(SRC_C:%.c=$(B)/host/%.o)
OFF_O     := $(OFF_C:%.c=$(B)/host/%.o)
LIBSWING  := $(B)/host/libswing.a
LIBOFF    := $(B)/host/liboffline.a
# runtime library per scalar type: $(B)/rt-<scalar>/libswingrt.a. Its objects see only include/
# and runtime/ (no -Isrc -Ioffline): a runtime file that includes a host header fails to compile.
rtlib      = $(B)/rt-$(1)/libswingrt.a
RT_CFLAGS  = $(WARN) $(CFLAGS) $(EXTRA_CFLAGS) -Iinclude -Iruntime

ifeq ($(SOLVER),ipopt)
IPOPT_OK  := $(shell pkg-config --exists ipopt && echo yes)
ifneq ($(IPOPT_OK),yes)
$(error SOLVER=ipopt needs Ipopt: apt-get install coinor-libipopt-dev liblapack-dev libblas-dev)
endif
endif
HAVE_IPOPT := $(shell pkg-config --exists ipopt 2>/dev/null && echo yes)
ifeq ($(HAVE_IPOPT)$(wildcard offline/ipopt_backend.c),yesoffline/ipopt_backend.c)
IPOPT_O   := $(B)/host/offline/ipopt_backend.o
IPOPT_DEF := -DSWING_HAVE_IPOPT
IPOPT_LIBS := $(shell pkg-config --libs ipopt)
endif

TOOL      := $(B)/swingopt
GEN       := generated

.PHONY: all offline test bench clean help tools
all: $(TOOL) $(call rtlib,double)

help:
	@echo "make offline TASK=shoulder   optimise tasks/<TASK>.task -> $(GEN)/swing_gen_<TASK>.h"
	@echo "make test                    build everything and run the regression suite"
	@echo "make bench                   print solve-time / per-tick / size figures"

# ---- host library (double) and offline tool ------------------------------------------------
$(B)/host/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(IPOPT_DEF) -MMD -MP -c $< -o $@

$(B)/host/offline/ipopt_backend.o: offline/ipopt_backend.c
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) -DSWING_HAVE_IPOPT $(shell pkg-config --cflags ipopt) -Wno-strict-prototypes -MMD -MP -c $< -o $@

$(LIBSWING): $(SRC_O)
	@mkdir -p $(dir $@)
	@rm -f $@; printf '!<arch>\n' > $@; $(if $^,$(AR) rcs $@ $^,true)

$(LIBOFF): $(OFF_O) $(IPOPT_O)
	@mkdir -p $(dir $@)
	@rm -f $@; printf '!<arch>\n' > $@; $(if $^,$(AR) rcs $@ $^,true)

$(TOOL): $(B)/host/offline/swingopt_main.o $(LIBOFF) $(LIBSWING)
	$(CC) $(ALLCFLAGS) -o $@ $^ $(IPOPT_LIBS) $(LDLIBS) -lpthread

tools: $(TOOL)

offline: $(TOOL)
	@mkdir -p $(GEN)
	$(TOOL) tasks/$(TASK).task -o $(GEN)/swing_gen_$(TASK).h --solver $(SOLVER) $(ARGS)

# ---- runtime, per scalar type ----------------------------------------------------------------
define RT_RULES
$(B)/rt-$(1)/%.o: runtime/%.c
	@mkdir -p $$(dir $$@)
	$$(CC) $$(RT_CFLAGS) $$(SCALAR_DEF_$(1)) -MMD -MP -c $$< -o $$@
$(B)/rt-$(1)/libswingrt.a: $$(RT_C:runtime/%.c=$(B)/rt-$(1)/%.o)
	@mkdir -p $$(dir $$@); rm -f $$@; printf '!<arch>\n' > $$@; $$(if $$^,$$(AR) rcs $$@ $$^,true)
endef
$(foreach s,double float q16,$(eval $(call RT_RULES,$(s))))

# ---- tests -------------------------------------------------------------------------------------
# Host tests: tests/test_<module>.c, each one program linked against everything (double).
# Runtime tests: tests/rt_<name>.c, built and run once per scalar type.
HOST_TESTS := $(patsubst tests/%.c,$(B)/tests/%,$(sort $(wildcard tests/test_*.c)))
RT_TEST_C  := $(sort $(wildcard tests/rt_*.c))
RT_TESTS   := $(foreach s,double float q16,$(patsubst tests/%.c,$(B)/tests/$(s)/%,$(RT_TEST_C)))
TEST_EXTRA ?=
BENCH_EXTRA ?=

$(B)/tests/%: tests/%.c $(LIBOFF) $(LIBSWING) $(call rtlib,double) tests/swing_test.h
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(IPOPT_DEF) -Iruntime -Itests -o $@ $< $(LIBOFF) $(LIBSWING) $(call rtlib,double) $(IPOPT_LIBS) $(LDLIBS) -lpthread

define RT_TEST_RULES
$(B)/tests/$(1)/%: tests/%.c $(LIBOFF) $(LIBSWING) $(call rtlib,$(1)) tests/swing_test.h
	@mkdir -p $$(dir $$@)
	$$(CC) $$(ALLCFLAGS) $$(IPOPT_DEF) $$(SCALAR_DEF_$(1)) -Iruntime -Itests -o $$@ $$< $(LIBOFF) $(LIBSWING) $(call rtlib,$(1)) $(IPOPT_LIBS) $(LDLIBS) -lpthread
endef
$(foreach s,double float q16,$(eval $(call RT_TEST_RULES,$(s))))

-include mk/*.mk

# make test: the test programs are independent, so they run as parallel jobs (TEST_JOBS, default
# the number of cores; output printed per job as it ends), beside one job that runs the
# TEST_EXTRA targets one after the other (they share build products: one at a time). The
# summary names every failure. `make test TEST_JOBS=1` runs everything in sequence.
TEST_JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
TEST_FAILED := $(B)/test-failures
TEST_RUNS   := $(addprefix run-test/,$(HOST_TESTS) $(RT_TESTS)) run-extra

test:
	@$(MAKE) --no-print-directory $(if $(findstring jobserver,$(MAKEFLAGS)),,-j$(TEST_JOBS)) \
	    --output-sync=target test-build
	@$(MAKE) --no-print-directory $(if $(findstring jobserver,$(MAKEFLAGS)),,-j$(TEST_JOBS)) \
	    --output-sync=target test-run

test-build: $(TOOL) $(HOST_TESTS) $(RT_TESTS)

test-clear:
	@mkdir -p $(B); rm -f $(TEST_FAILED)

# not .PHONY: make skips implicit rules for phony targets; these names are never files
run-test/%: % | test-clear
	@echo "== $*"; ./$* || { echo "FAILED: $*"; echo "$*" >> $(TEST_FAILED); }

run-extra: | test-clear
	@for t in $(TEST_EXTRA); do \
	    echo "== make $$t"; \
	    $(MAKE) --no-print-directory $$t || { echo "FAILED: make $$t"; echo "make $$t" >> $(TEST_FAILED); }; \
	done

test-run: $(TEST_RUNS)
	@if [ -s $(TEST_FAILED) ]; then echo "make test: FAILURES:"; cat $(TEST_FAILED); exit 1; fi; \
	echo "make test: all passed"

.PHONY: test test-build test-clear test-run run-extra

bench: $(TOOL) $(BENCH_EXTRA)

clean:
	rm -rf $(B)

-include $(shell find $(B) -name '*.d' 2>/dev/null)
