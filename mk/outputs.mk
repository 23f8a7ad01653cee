# mk/outputs.mk - reports, install, the control-loop example.
# make install PREFIX=/opt/x [SCALAR=double|float|q16] [DESTDIR=...]   headers, libs, tool, .pc
# make uninstall PREFIX=/opt/x      removes exactly what the manifest of that install lists
# make example                      builds and runs examples/swing_loop.c against build/
# install-test (in "make test"): install into a temp prefix, build the example with pkg-config,
# run it, uninstall, check the prefix is empty again.

.PHONY: install uninstall example install-test report-figures

# The tool's --csv/--svg/--json closed-loop run (offline/swing_report.c) steps the runtime
# controller, so the tool links the double runtime too (appended to the tool's prerequisites).
$(TOOL): $(call rtlib,double)

SWING_VERSION := 0.1
INSTALL_HDRS  := $(sort $(wildcard include/*.h))
INST          = $(DESTDIR)$(PREFIX)
MANIFEST_REL  := share/swingopt/install-manifest

# Every directory install creates and every file it writes is recorded ("d path" / "f path"),
# so uninstall removes exactly those: files first, then the directories it created, if empty.
install: $(TOOL) $(call rtlib,$(SCALAR)) $(LIBSWING) swingopt.pc.in
	@set -e; P='$(INST)'; man="$$P/$(MANIFEST_REL)"; \
	if [ -e "$$man" ]; then \
	    echo "install: $$man exists: make uninstall PREFIX=$(PREFIX) first"; exit 1; fi; \
	list=$$(mktemp); \
	mkd() { if [ ! -d "$$1" ]; then mkdir "$$1"; echo "d $$1" >> "$$list"; fi; }; \
	put() { install -m "$$1" "$$2" "$$3"; echo "f $$3" >> "$$list"; }; \
	if [ ! -d "$$P" ]; then mkdir -p "$$P"; echo "d $$P" >> "$$list"; fi; \
	for d in include include/swingopt lib lib/pkgconfig bin share share/swingopt; do \
	    mkd "$$P/$$d"; done; \
	for h in $(INSTALL_HDRS); do put 644 "$$h" "$$P/include/swingopt/$${h##*/}"; done; \
	put 644 $(call rtlib,$(SCALAR)) "$$P/lib/libswingrt.a"; \
	put 644 $(LIBSWING) "$$P/lib/libswing.a"; \
	put 755 $(TOOL) "$$P/bin/swingopt"; \
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@SCALAR@|$(SCALAR)|' \
	    -e 's|@SCALAR_DEF@|$(SCALAR_DEF_$(SCALAR))|' -e 's|@VERSION@|$(SWING_VERSION)|' \
	    swingopt.pc.in > "$$P/lib/pkgconfig/swingopt.pc"; \
	chmod 644 "$$P/lib/pkgconfig/swingopt.pc"; echo "f $$P/lib/pkgconfig/swingopt.pc" >> "$$list"; \
	echo "f $$man" >> "$$list"; install -m 644 "$$list" "$$man"; rm -f "$$list"; \
	echo "installed swingopt $(SWING_VERSION) ($(SCALAR) runtime) into $$P:"; \
	echo "  include/swingopt/ ($(words $(INSTALL_HDRS)) headers), lib/libswingrt.a, lib/libswing.a,"; \
	echo "  bin/swingopt, lib/pkgconfig/swingopt.pc; manifest $(MANIFEST_REL)"

uninstall:
	@set -e; P='$(INST)'; man="$$P/$(MANIFEST_REL)"; \
	if [ ! -f "$$man" ]; then echo "uninstall: no $$man: nothing installed by make install there"; exit 1; fi; \
	grep '^f ' "$$man" | cut -c3- | while read -r f; do [ "$$f" = "$$man" ] || rm -f "$$f"; done; \
	dirs=$$(grep '^d ' "$$man" | cut -c3- | sort -r); rm -f "$$man"; \
	for d in $$dirs; do rmdir "$$d" 2>/dev/null || echo "uninstall: kept $$d (not empty)"; done; \
	echo "uninstalled swingopt from $$P"

# ---- the control-loop example against the build tree -------------------------------------------
EX_B := $(B)/examples
EX_TASK ?= shoulder
example: $(TOOL) $(call rtlib,double) $(LIBSWING)
	@mkdir -p $(EX_B)
	@$(TOOL) tasks/$(EX_TASK).task -o $(EX_B)/swing_gen_$(EX_TASK).h -q
	$(CC) $(WARN) $(CFLAGS) -D_POSIX_C_SOURCE=200809L -Iinclude -I$(EX_B) \
	    -DSWING_EXAMPLE_HEADER='"swing_gen_$(EX_TASK).h"' -DSWING_EXAMPLE_PARAMS=swing_gen_$(EX_TASK) \
	    examples/swing_loop.c $(call rtlib,double) $(LIBSWING) -lm -o $(EX_B)/swing_loop
	./$(EX_B)/swing_loop

# ---- install into a temp prefix, build the example through pkg-config, uninstall ---------------
install-test: $(TOOL) $(call rtlib,double) $(LIBSWING)
	@set -e; command -v pkg-config >/dev/null || { echo "install-test: skipped: pkg-config not found (apt-get install pkg-config)"; exit 0; }; \
	pre=$$(mktemp -d); work=$$(mktemp -d); trap 'rm -rf "$$pre" "$$work"' EXIT; \
	$(MAKE) --no-print-directory install PREFIX="$$pre" SCALAR=double >/dev/null; \
	export PKG_CONFIG_PATH="$$pre/lib/pkgconfig"; \
	cflags=$$(pkg-config --cflags swingopt); libs=$$(pkg-config --libs swingopt); \
	echo "  pkg-config --cflags --libs swingopt: $$cflags $$libs"; \
	"$$pre/bin/swingopt" tasks/shoulder.task -o "$$work/swing_gen_shoulder.h" -q; \
	$(CC) -std=c99 -pedantic -Wall -Wextra -Werror -D_POSIX_C_SOURCE=200809L $(EXTRA_CFLAGS) \
	    -I"$$work" examples/swing_loop.c $$cflags $$libs -o "$$work/swing_loop"; \
	"$$work/swing_loop" > "$$work/run.log" || { cat "$$work/run.log"; echo "install-test: example failed"; exit 1; }; \
	tail -1 "$$work/run.log"; \
	$(MAKE) --no-print-directory uninstall PREFIX="$$pre" >/dev/null; \
	left=$$(find "$$pre" -mindepth 1 | head -5); \
	if [ -n "$$left" ]; then echo "install-test: uninstall left: $$left"; exit 1; fi; \
	echo "install-test: installed, built the example via pkg-config, ran it, uninstalled (prefix empty)"

TEST_EXTRA += install-test
