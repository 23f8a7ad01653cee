# mk/input.mk - task-file parser, generated-header writer, bad-input suite and fuzzing.
# header-compile-test and bad-input-test run in "make test" (TEST_EXTRA); "make fuzz" does not
# (CI runs it: make fuzz FUZZ_SECONDS=60: the parser, then the runtime, 60 s each).

.PHONY: header-compile-test bad-input-test fuzz

# ---- generated header compiles under every scalar type and checks its own checksum ---------
HDRCHK := $(B)/hdrcheck
header-compile-test: $(B)/tests/test_header
	@mkdir -p $(HDRCHK)
	@./$(B)/tests/test_header --emit $(HDRCHK)/swing_gen_sample.h
	@set -e; ccs="$(CC)"; \
	if [ "$(CC)" != clang ] && command -v clang >/dev/null 2>&1; then ccs="$$ccs clang"; fi; \
	for cc in $$ccs; do for s in double float q16; do \
	    case $$s in double) d=-DSWING_SCALAR_DOUBLE;; float) d=-DSWING_SCALAR_FLOAT;; \
	                q16) d=-DSWING_SCALAR_Q16;; esac; \
	    exe=$(HDRCHK)/check_$$(basename $$cc)_$$s; \
	    $$cc $(WARN) -O2 $$d -Iinclude -I$(HDRCHK) tests/header_check.c -o $$exe; \
	    printf '%-6s ' $$(basename $$cc); ./$$exe $(HDRCHK)/swing_gen_sample.h; \
	done; done

# ---- bad task files through the CLI (or the stand-in driver until build/swingopt exists) -------
BAD_DRIVER := $(B)/tests/bad_input_driver
$(BAD_DRIVER): tests/bad_input_driver.c $(LIBSWING)
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) -o $@ $< $(LIBSWING) $(LDLIBS)

bad-input-test: $(BAD_DRIVER)
	@SWINGOPT="$(if $(wildcard $(TOOL)),$(TOOL),$(BAD_DRIVER))" sh tests/test_bad_input.sh

# ---- libFuzzer over swing_task_parse ------------------------------------------------------------
FUZZ_SECONDS ?= 60
FUZZ_CC ?= clang
FUZZ_BIN := $(B)/fuzz/fuzz_task
FUZZ_FLAGS := -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
              -Iinclude -D_POSIX_C_SOURCE=200809L
fuzz:
	@mkdir -p $(B)/fuzz $(B)/fuzz/corpus
	@if ! $(FUZZ_CC) $(FUZZ_FLAGS) -o $(FUZZ_BIN) fuzz/fuzz_task.c src/swing_task.c \
	        src/swing_model.c -lm 2>$(B)/fuzz/build.log; then \
	    echo "skipped: clang with libFuzzer not available ($(FUZZ_CC) -fsanitize=fuzzer failed;" \
	         "apt-get install clang libclang-rt-14-dev; see $(B)/fuzz/build.log)"; \
	else \
	    echo "fuzzing swing_task_parse for $(FUZZ_SECONDS) s (corpus fuzz/corpus, new inputs in $(B)/fuzz/corpus)"; \
	    $(FUZZ_BIN) -max_total_time=$(FUZZ_SECONDS) -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
	        -dict=fuzz/task.dict -artifact_prefix=$(B)/fuzz/ -print_final_stats=1 \
	        $(B)/fuzz/corpus fuzz/corpus; \
	fi

# ---- libFuzzer over the runtime: swing_ctrl_init + swing_ctrl_step, double, float and q16 -------
# (issue 10) Each storage's runtime + fuzz/fuzz_rt_body.c is one relocatable object with only its
# entry global (as the tool's rtgate objects), so one binary fuzzes all three number types.
FUZZ_RT := $(B)/fuzz/rt
FUZZ_RT_BIN := $(FUZZ_RT)/fuzz_rt
FUZZ_RT_FLAGS := -std=c99 -g -O1 -fsanitize=address,undefined -fno-sanitize-recover=all \
                 -Iinclude -Iruntime -D_POSIX_C_SOURCE=200809L
FUZZ_RT_SECONDS ?= $(FUZZ_SECONDS)
.PHONY: fuzz-rt-build fuzz-rt
fuzz-rt-build:
	@mkdir -p $(FUZZ_RT) $(FUZZ_RT)/corpus
	@set -e; for s in double float q16; do \
	    case $$s in double) d=-DSWING_SCALAR_DOUBLE;; float) d=-DSWING_SCALAR_FLOAT;; \
	                q16) d=-DSWING_SCALAR_Q16;; esac; \
	    objs=""; for f in $(RT_C) fuzz/fuzz_rt_body.c; do \
	        o=$(FUZZ_RT)/$$s-$$(basename $$f .c).o; \
	        $(FUZZ_CC) $(FUZZ_RT_FLAGS) -fsanitize=fuzzer-no-link $$d -DFUZZ_RT_ENTRY=fuzz_rt_$$s \
	            -c $$f -o $$o; objs="$$objs $$o"; done; \
	    $(LD) -r -o $(FUZZ_RT)/$$s.tmp.o $$objs; \
	    $(OBJCOPY) --keep-global-symbol=fuzz_rt_$$s $(FUZZ_RT)/$$s.tmp.o $(FUZZ_RT)/$$s.o; \
	done; \
	$(FUZZ_CC) $(FUZZ_RT_FLAGS) -fsanitize=fuzzer -o $(FUZZ_RT_BIN) fuzz/fuzz_rt.c \
	    $(FUZZ_RT)/double.o $(FUZZ_RT)/float.o $(FUZZ_RT)/q16.o -lm
# libFuzzer missing is a skip; with it present, a runtime fuzz target that does not build fails.
fuzz-rt:
	@mkdir -p $(B)/fuzz
	@if ! printf 'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n);\nint LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n) { (void)d; (void)n; return 0; }\n' \
	        | $(FUZZ_CC) -x c -fsanitize=fuzzer -o $(B)/fuzz/probe - >/dev/null 2>&1; then \
	    echo "skipped: clang with libFuzzer not available ($(FUZZ_CC) -fsanitize=fuzzer failed;" \
	         "apt-get install clang libclang-rt-14-dev)"; \
	elif ! $(MAKE) --no-print-directory fuzz-rt-build >$(B)/fuzz/rt-build.log 2>&1; then \
	    cat $(B)/fuzz/rt-build.log; echo "FAILED: the runtime fuzz target did not build"; exit 1; \
	else \
	    echo "fuzzing swing_ctrl_init + swing_ctrl_step (double, float, q16) for $(FUZZ_RT_SECONDS) s" \
	         "(corpus fuzz/corpus_rt, new inputs in $(FUZZ_RT)/corpus)"; \
	    $(FUZZ_RT_BIN) -max_total_time=$(FUZZ_RT_SECONDS) -max_len=4096 -timeout=10 \
	        -rss_limit_mb=2048 -artifact_prefix=$(FUZZ_RT)/ -print_final_stats=1 \
	        $(FUZZ_RT)/corpus fuzz/corpus_rt; \
	fi
fuzz: fuzz-rt

TEST_EXTRA += header-compile-test bad-input-test

# ---- the runtime's own init as a check inside the tool (issue 10): the runtime built for each
# storage plus offline/rtgate/swing_rtgate_rt.c, linked into one relocatable object whose only
# global symbol is swing_rtgate_<storage> (objcopy --keep-global-symbol), so the double, float
# and q16 runtimes coexist in build/swingopt (swing_rtgate.h).
OBJCOPY ?= objcopy
RTGATE_O := $(foreach s,double float q16,$(B)/rtgate/rtgate_$(s).o)
define RTGATE_RULES
$(B)/rtgate/$(1)/shim.o: offline/rtgate/swing_rtgate_rt.c offline/swing_rtgate.h
	@mkdir -p $$(dir $$@)
	$$(CC) $$(ALLCFLAGS) $$(SCALAR_DEF_$(1)) -DSWING_RTGATE_ENTRY=swing_rtgate_$(1) -Iruntime -c $$< -o $$@
$(B)/rtgate/rtgate_$(1).o: $(B)/rtgate/$(1)/shim.o $$(RT_C:runtime/%.c=$(B)/rt-$(1)/%.o)
	$$(LD) -r -o $$@.tmp $$^
	$$(OBJCOPY) --keep-global-symbol=swing_rtgate_$(1) $$@.tmp $$@
	@rm -f $$@.tmp
endef
$(foreach s,double float q16,$(eval $(call RTGATE_RULES,$(s))))
$(TOOL): $(RTGATE_O)
