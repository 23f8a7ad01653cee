# mk/hygiene.mk - checks CI runs beyond "make test" (issue 5 "Hygiene in CI"):
#   make sanitize     the whole suite under -fsanitize=address,undefined (every scalar build:
#                     the rt_* tests run for double, float and q16 anyway)
#   make clang-test   the suite built with clang -Werror
#   make valgrind     the offline tool and a SIL program under valgrind --error-exitcode
#   make static       cppcheck and clang-tidy over src/ runtime/ offline/
#   make repro        the offline tool's header is byte-identical across -O0/-O2 and two runs
# Each prints "skipped: <tool> not found" when its tool is missing.

.PHONY: sanitize clang-test valgrind static repro ci-extra

SAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
sanitize:
	@$(MAKE) --no-print-directory B=build/asan OPT=-O1 EXTRA_CFLAGS="$(SAN_FLAGS)" \
	    test

clang-test:
	@if command -v clang >/dev/null 2>&1; then \
	    $(MAKE) --no-print-directory B=build/clang CC=clang test; \
	else echo "skipped: clang not found"; fi

valgrind: $(TOOL)
	@if command -v valgrind >/dev/null 2>&1; then \
	    mkdir -p $(B)/vg && \
	    valgrind -q --error-exitcode=9 --leak-check=full $(TOOL) tasks/shoulder.task \
	        -o $(B)/vg/swing_gen_shoulder.h --starts 4 --threads 1 -q && \
	    for t in $(wildcard $(B)/tests/test_sil* $(B)/tests/double/rt_sil*); do \
	        echo "valgrind $$t"; valgrind -q --error-exitcode=9 ./$$t >/dev/null || exit 1; done && \
	    echo "valgrind: clean"; \
	else echo "skipped: valgrind not found"; fi

# cppcheck: --suppress=variableScope because the house style (Linux kernel, STYLE.md) declares
# locals at the top of their block; every other finding fails the build, and the few inline
# suppressions in the code say why next to the line.
static:
	@if command -v cppcheck >/dev/null 2>&1; then \
	    cppcheck --std=c99 --enable=warning,style,performance,portability --error-exitcode=1 \
	        --inline-suppr --quiet -Iinclude -Isrc -Ioffline -Iruntime \
	        --suppress=missingIncludeSystem --suppress=variableScope src runtime offline \
	    && echo "cppcheck: clean"; \
	else echo "skipped: cppcheck not found"; fi
	@if command -v clang-tidy >/dev/null 2>&1; then \
	    ip=""; pkg-config --exists ipopt 2>/dev/null && ip="$$(pkg-config --cflags ipopt) -DSWING_HAVE_IPOPT"; \
	    for f in src/*.c runtime/*.c offline/*.c; do \
	        case $$f in offline/ipopt_backend.c) [ -n "$$ip" ] || continue;; esac; \
	        clang-tidy -quiet $$f -- -std=c99 -Iinclude -Isrc -Ioffline -Iruntime \
	            -D_POSIX_C_SOURCE=200809L $$ip 2>/dev/null | grep -E 'warning:|error:' && exit 1; \
	    done; echo "clang-tidy: clean (default clang-analyzer checks)"; \
	else echo "skipped: clang-tidy not found"; fi

repro:
	@set -e; mkdir -p build/repro; \
	$(MAKE) --no-print-directory B=build/repro/O0 OPT=-O0 build/repro/O0/swingopt >/dev/null; \
	$(MAKE) --no-print-directory B=build/repro/O2 OPT=-O2 build/repro/O2/swingopt >/dev/null; \
	for t in shoulder throw; do \
	    build/repro/O0/swingopt tasks/$$t.task -o build/repro/$$t.O0.h -q --threads 1; \
	    build/repro/O2/swingopt tasks/$$t.task -o build/repro/$$t.O2a.h -q --threads 2; \
	    build/repro/O2/swingopt tasks/$$t.task -o build/repro/$$t.O2b.h -q --threads 1; \
	    cmp build/repro/$$t.O0.h build/repro/$$t.O2a.h; cmp build/repro/$$t.O2a.h build/repro/$$t.O2b.h; \
	    echo "repro $$t: -O0 / -O2, 1 / 2 threads, two runs: byte-identical"; \
	done

ci-extra: sanitize clang-test valgrind static repro

# make test's quick clang pass over the firmware code (the full clang suite is clang-test, in
# CI): runtime/*.c built with clang -Werror in every scalar type, so a warning only clang gives
# (e.g. an unused static inline function) fails make test, not only CI
.PHONY: clang-runtime
clang-runtime:
	@if command -v clang >/dev/null 2>&1; then \
	    for s in DOUBLE FLOAT Q16; do for f in $(RT_C); do \
	        clang $(WARN) -O2 -Iinclude -Iruntime -DSWING_SCALAR_$$s -c $$f -o /dev/null \
	            || { echo "clang-runtime: $$f ($$s) fails"; exit 1; }; done; done && \
	    echo "clang-runtime: runtime/*.c clean with clang -Werror (double, float, q16)"; \
	else echo "skipped: clang not found"; fi
TEST_EXTRA += clang-runtime
