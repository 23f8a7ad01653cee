# mk/runtime.mk - runtime targets (included by the Makefile):
#   make mcu            cross-build the runtime: Cortex-M4F (float) and Cortex-M0+ (q16); flash,
#                       RAM, worst-case stack; proves no float/libm in q16, no malloc/stdio anywhere
#   make mcu-test       run both images under qemu over the recorded measurements, compare with the
#                       host builds (q16 bit-identical, float within RT_FLOAT_TOL), instructions/tick
#   make bench-runtime  callgrind instructions per tick for each host build, plus the qemu figures
#   make mcu-vectors    regenerate mcu/rt_vectors.h (python3)
ARM_CC   ?= arm-none-eabi-gcc
ARM_SIZE ?= arm-none-eabi-size
ARM_NM   ?= arm-none-eabi-nm
QEMU_ARM ?= qemu-system-arm
HAVE_ARM  := $(shell command -v $(ARM_CC) >/dev/null 2>&1 && echo yes)
HAVE_QEMU := $(shell command -v $(QEMU_ARM) >/dev/null 2>&1 && echo yes)
HAVE_VG   := $(shell command -v valgrind >/dev/null 2>&1 && echo yes)
HAVE_PY   := $(shell command -v python3 >/dev/null 2>&1 && echo yes)
# the size, stack and compare reports are python3 scripts (mcu/report.py)
ifneq ($(HAVE_PY),yes)
HAVE_ARM  :=
ARM_CC_MISSING_WHY := python3 not found (mcu/report.py)
endif
MCU       := $(B)/mcu
ICOUNT_SHIFT ?= 10

MCU_WARN  := -std=c99 -Wall -Wextra -Werror -Wshadow -Wconversion -Wdouble-promotion \
             -Wstrict-prototypes -Wmissing-prototypes -Werror=vla
MCU_OPT_m4f ?= -Os
MCU_OPT_m0p ?= -Os
MCU_COMMON := -g -ffreestanding -ffunction-sections -fdata-sections -fstack-usage \
              -fcallgraph-info=su -Iinclude -Iruntime -Imcu
MCU_m4f   := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -DSWING_SCALAR_FLOAT
MCU_m0p   := -mcpu=cortex-m0plus -mthumb -DSWING_SCALAR_Q16
MCU_BOARD_m4f := mps2-an386
MCU_BOARD_m0p := microbit
MCU_SCALAR_m4f := float
MCU_SCALAR_m0p := q16
RT_FLOAT_TOL ?= 1e-4

# $(1): board, $(2): elf (shell words allowed)
QEMU_RUN = timeout 60 $(QEMU_ARM) -M $(1) -display none -monitor none -serial none \
    -chardev stdio,id=sh0 -semihosting-config enable=on,target=native,chardev=sh0 \
    -icount shift=$(ICOUNT_SHIFT) -kernel $(2)

define MCU_RULES
$(MCU)/$(1)/rt/%.o: runtime/%.c runtime/swing_arith.h include/swing_scalar.h include/swing_ctrl.h include/swing_params.h mk/runtime.mk
	@mkdir -p $$(dir $$@)
	$(ARM_CC) $(MCU_WARN) $(MCU_OPT_$(1)) $(MCU_COMMON) $(MCU_$(1)) -c $$< -o $$@
$(MCU)/$(1)/img/%.o: mcu/%.c mcu/rt_image.h mcu/rt_vectors.h include/swing_ctrl.h mk/runtime.mk
	@mkdir -p $$(dir $$@)
	$(ARM_CC) $(MCU_WARN) -Os $(MCU_COMMON) $(MCU_$(1)) -c $$< -o $$@
$(MCU)/$(1)/rt_image.elf: $(RT_C:runtime/%.c=$(MCU)/$(1)/rt/%.o) $(MCU)/$(1)/img/rt_image.o \
                          $(MCU)/$(1)/img/startup.o mcu/cm.ld
	$(ARM_CC) $(MCU_$(1)) -nostdlib -nostartfiles -T mcu/cm.ld -Wl,--gc-sections \
	    -Wl,-Map=$(MCU)/$(1)/rt_image.map -o $$@ $$(filter %.o,$$^) -lgcc
endef
$(foreach t,m4f m0p,$(eval $(call MCU_RULES,$(t))))

# host build of the same image body, per scalar type, for the comparisons and callgrind
$(MCU)/host-%/rt_image: mcu/rt_image.c mcu/host_main.c mcu/rt_image.h mcu/rt_vectors.h $(B)/rt-%/libswingrt.a
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(SCALAR_DEF_$*) -Iruntime -Imcu -o $@ mcu/rt_image.c mcu/host_main.c $(B)/rt-$*/libswingrt.a $(LDLIBS)

.PHONY: mcu mcu-test bench-runtime mcu-vectors
mcu-vectors:
	python3 mcu/gen_vectors.py mcu/rt_vectors.h

ifeq ($(HAVE_ARM),yes)
mcu: $(MCU)/m4f/rt_image.elf $(MCU)/m0p/rt_image.elf
	@for t in m4f m0p; do \
	    echo "== $$t runtime objects (flash = text + data, static RAM = data + bss):"; \
	    $(ARM_SIZE) -t $(MCU)/$$t/rt/*.o | sed 's/^/   /'; \
	    python3 mcu/report.py stack $(MCU)/$$t/rt swing_ctrl_step swing_ctrl_init || exit 1; \
	    python3 mcu/report.py flash $(MCU)/$$t/rt_image.map || exit 1; \
	    if $(ARM_NM) $(MCU)/$$t/rt/*.o | grep -E ' U (malloc|free|calloc|realloc|printf|puts|exit|abort|fopen)$$'; then \
	        echo "FAIL: $$t runtime calls the C library"; exit 1; fi; \
	done
	@if $(ARM_NM) $(MCU)/m0p/rt/*.o | grep -E ' U (__aeabi_[fd]|__aeabi_[ui]*[fd]2|sin|cos|sqrt|floor|ceil|fabs|__.*[sd]f)'; then \
	    echo "FAIL: q16 M0+ runtime uses floating point"; exit 1; fi
	@echo "q16 M0+ runtime: undefined symbols are only:" $$($(ARM_NM) -u $(MCU)/m0p/rt/*.o | awk '{print $$2}' | sort -u | tr '\n' ' ')
	@echo "q16 M0+ runtime: no __aeabi_f*/__aeabi_d* soft-float helpers, no libm; no malloc/stdio in either build"
else
mcu:
	@echo "skipped: $(if $(ARM_CC_MISSING_WHY),$(ARM_CC_MISSING_WHY),$(ARM_CC) not found)"
endif

ifeq ($(HAVE_ARM)$(HAVE_QEMU),yesyes)
mcu-test: mcu $(MCU)/host-float/rt_image $(MCU)/host-q16/rt_image
	@set -e; for t in m4f m0p; do \
	    s=$$( [ $$t = m4f ] && echo float || echo q16 ); \
	    b=$$( [ $$t = m4f ] && echo $(MCU_BOARD_m4f) || echo $(MCU_BOARD_m0p) ); \
	    $(call QEMU_RUN,$$b,$(MCU)/$$t/rt_image.elf) > $(MCU)/$$t/qemu.out || { echo "FAIL: qemu $$t exit $$?"; cat $(MCU)/$$t/qemu.out; exit 1; }; \
	    ./$(MCU)/host-$$s/rt_image > $(MCU)/host-$$s/host.out; \
	    python3 mcu/report.py compare $$t $(MCU)/$$t/qemu.out $(MCU)/host-$$s/host.out $$s $(RT_FLOAT_TOL); \
	done
else
mcu-test:
	@if [ "$(HAVE_ARM)" != yes ]; then echo "skipped: $(if $(ARM_CC_MISSING_WHY),$(ARM_CC_MISSING_WHY),$(ARM_CC) not found)"; \
	else echo "skipped: $(QEMU_ARM) not found"; fi
endif
TEST_EXTRA += mcu-test

bench-runtime: $(MCU)/host-double/rt_image $(MCU)/host-float/rt_image $(MCU)/host-q16/rt_image
ifeq ($(HAVE_VG),yes)
	@for s in double float q16; do \
	    valgrind --tool=callgrind --toggle-collect=swing_ctrl_step --callgrind-out-file=$(MCU)/host-$$s/cg.out \
	        ./$(MCU)/host-$$s/rt_image > /dev/null 2>&1; \
	    ir=$$(awk '/^summary:/{print $$2}' $(MCU)/host-$$s/cg.out); \
	    echo "host $$s: callgrind $$ir instructions in swing_ctrl_step over 1400 ticks = $$((ir / 1400)) per tick (x86-64 gcc $(OPT))"; \
	done
else
	@echo "skipped: valgrind not found (host instruction counts)"
endif
	@$(MAKE) --no-print-directory mcu-test
BENCH_EXTRA += bench-runtime
