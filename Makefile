# bearingsim - build, test, benchmark, install.
#
#   make            build build/bearingsim and libbearingsim (installs missing libraries as root)
#   make run        build, run the default scenario and the paper's cases
#   make test       unit tests (cmocka) and end-to-end scripts
#   make bench      speed and memory figures
#   make fuzz       every libFuzzer harness in tests/fuzz, FUZZ_SECONDS each (clang)
#   make install    PREFIX=/usr/local DESTDIR=  (program, library, headers, pkg-config file)
#   make SANITIZE=address,undefined test
#   make WERROR=1   warnings are errors (CI; make build-all compiles tests and benchmarks too)

PREFIX  ?= /usr/local
BINDIR  ?= $(PREFIX)/bin
LIBDIR  ?= $(PREFIX)/lib
INCDIR  ?= $(PREFIX)/include
DATADIR ?= $(PREFIX)/share/bearingsim
MANDIR  ?= $(PREFIX)/share/man
PCDIR   ?= $(LIBDIR)/pkgconfig
DESTDIR ?=

.DEFAULT_GOAL := all
CC      ?= cc
B       := build
PKGS    := fftw3 cairo libconfig ncursesw panelw matio sndfile
FUZZ_SECONDS ?= 20

# The version lives in one place, include/bearingsim/version.h.
version_part = $(shell sed -n 's/^\#define BS_VERSION_$(1) \([0-9]*\)$$/\1/p' include/bearingsim/version.h)
VERSION := $(call version_part,MAJOR).$(call version_part,MINOR).$(call version_part,PATCH)
SOMAJOR := $(call version_part,MAJOR)

WARN    := -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
           -Wpointer-arith -Wformat=2 -Wundef
OPT     ?= -O2 -g
# -ffp-contract=off: a multiply and an add stay two roundings even where the
# target has fused multiply-add (-march=native, the AVX-512 lanes), so the
# fused kernels stay bit-identical to the generic path on any machine.
BASE_CFLAGS := -std=c11 -D_DEFAULT_SOURCE -D_XOPEN_SOURCE=600 $(OPT) $(WARN) -ffp-contract=off \
	-Iinclude -Isrc -MMD -MP
ifneq ($(WERROR),)
BASE_CFLAGS += -Werror
endif
ifneq ($(SANITIZE),)
BASE_CFLAGS += -fsanitize=$(SANITIZE) -fno-omit-frame-pointer -fno-sanitize-recover=all
LDFLAGS += -fsanitize=$(SANITIZE)
B := build-san
export LSAN_OPTIONS ?= suppressions=$(CURDIR)/tests/lsan.supp
export UBSAN_OPTIONS ?= print_stacktrace=1
endif
ifneq ($(FUZZ),)
# Set by `make fuzz` for its own build: clang, libFuzzer's coverage, sanitizers.
BASE_CFLAGS += -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
LDFLAGS += -fsanitize=address,undefined
B := build-fuzz
export LSAN_OPTIONS ?= suppressions=$(CURDIR)/tests/lsan.supp
endif

# Library flags come from pkg-config, cached per build directory.  Making a
# cache file first checks (and as root installs) what it needs, so a missing
# library stops make with tools/deps.sh's own message.  The build's and the
# tests' needs are separate files: `make` or `make run` on a bare machine must
# not leave a cache that a later `make test` would trust without cmocka.
NO_CONFIG_GOALS := clean distclean help uninstall
TEST_GOALS      := test unit e2e build-all
# (a single test binary, make build/tests/test_foo, counts as a test goal)
ifeq ($(filter $(NO_CONFIG_GOALS),$(MAKECMDGOALS)),)
include $(B)/config.mk
ifneq ($(filter $(TEST_GOALS) $(B)/tests/%,$(MAKECMDGOALS)),)
include $(B)/config-test.mk
endif
endif

$(B)/config.mk: tools/deps.sh Makefile
	@mkdir -p $(B)
	@sh tools/deps.sh build
	@{ echo "PKG_CFLAGS := $$(pkg-config --cflags $(PKGS))"; \
	   echo "PKG_LIBS := $$(pkg-config --libs $(PKGS))"; \
	   echo "FFTW_CFLAGS := $$(pkg-config --cflags fftw3)"; \
	   echo "CORE_LIBS := $$(pkg-config --libs fftw3) -lm -lpthread"; \
	   echo "LIGHT_LIBS := $$(pkg-config --libs libconfig)"; \
	   echo "GUI_LIBS := $$(pkg-config --libs cairo ncursesw panelw matio sndfile)"; } > $@.tmp
	@mv $@.tmp $@

$(B)/config-test.mk: tools/deps.sh Makefile
	@mkdir -p $(B)
	@sh tools/deps.sh test
	@{ echo "CMOCKA_CFLAGS := $$(pkg-config --cflags cmocka)"; \
	   echo "CMOCKA_LIBS := $$(pkg-config --libs cmocka)"; } > $@.tmp
	@mv $@.tmp $@

# User CFLAGS come last so they can override ours.
ALL_CFLAGS = $(BASE_CFLAGS) $(PKG_CFLAGS) $(CFLAGS)
CORE_CFLAGS = $(BASE_CFLAGS) $(FFTW_CFLAGS) $(CFLAGS)

CORE_SRC  := $(wildcard src/core/*.c)
FRONT_SRC := $(filter-out src/cli/main.c, \
             $(wildcard src/io/*.c src/config/*.c src/plot/*.c src/tui/*.c src/cli/*.c))
# The drawing half of the front-end (Cairo, ncurses, matio, sndfile) and the
# commands built on it go into a plugin that the program loads only when a
# command draws (src/cli/front_gui.h); the rest is linked into the program.
GUI_SRC   := $(wildcard src/plot/*.c src/tui/*.c src/io/signal_*.c) \
             $(wildcard src/cli/cmd_plot.c src/cli/cmd_tui.c src/cli/cmd_analyze.c \
                        src/cli/analyze_*.c src/cli/front_gui_table.c)
LIGHT_SRC := $(filter-out $(GUI_SRC),$(FRONT_SRC))
TEST_SRC  := $(wildcard tests/test_*.c)
TEST_SUPPORT_SRC := $(wildcard tests/support/*.c)
BENCH_SRC := $(wildcard tests/bench/bench_*.c)
FUZZ_SRC  := $(wildcard tests/fuzz/fuzz_*.c)

CORE_OBJ  := $(CORE_SRC:%.c=$(B)/%.o)
CORE_PIC  := $(CORE_SRC:%.c=$(B)/pic/%.o)
LIGHT_OBJ := $(LIGHT_SRC:%.c=$(B)/%.o)
GUI_PIC   := $(GUI_SRC:%.c=$(B)/pic/%.o)
# The test, bench and fuzz binaries link everything statically; the drawing
# objects are position-independent for the plugin and serve there too.
FRONT_OBJ := $(LIGHT_OBJ) $(GUI_PIC)
TEST_SUPPORT_OBJ := $(TEST_SUPPORT_SRC:%.c=$(B)/%.o)
TEST_BIN  := $(TEST_SRC:tests/%.c=$(B)/tests/%)
BENCH_BIN := $(BENCH_SRC:tests/bench/%.c=$(B)/bench/%)
FUZZ_BIN  := $(FUZZ_SRC:tests/fuzz/%.c=$(B)/fuzz/%)

CORE_LIB  := $(B)/libbearingsim.a
CORE_SO   := $(B)/libbearingsim.so.$(VERSION)
FRONT_LIB := $(B)/libbsfront.a
LIGHT_LIB := $(B)/libbslight.a
GUI_SO    := $(B)/libbearingsim-front-gui.so
BIN       := $(B)/bearingsim
PC_FILE   := $(B)/bearingsim.pc

.PHONY: all build-all run test unit e2e bench fuzz fuzz-build readme install uninstall clean distclean help
all: $(BIN) $(GUI_SO) $(CORE_LIB) $(CORE_SO) $(PC_FILE)

# Everything that compiles, tests and benchmarks included, without running
# any of it (CI builds this with warnings as errors).
build-all: all $(TEST_BIN) $(BENCH_BIN) $(BENCH_TOOLS)

# The core must stay free of front-end headers: it is compiled without them.
$(B)/src/core/%.o: src/core/%.c
	@mkdir -p $(@D)
	$(CC) $(CORE_CFLAGS) -c $< -o $@

# The shared library gets position-independent objects of its own, so the
# program keeps the faster non-PIC code.
$(B)/pic/src/core/%.o: src/core/%.c
	@mkdir -p $(@D)
	$(CC) $(CORE_CFLAGS) -fPIC -c $< -o $@

$(B)/pic/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -fPIC -c $< -o $@

# The installed paths are compiled into datadir.c and written into the
# pkg-config file; the stamp changes (and so rebuilds both) whenever they do,
# e.g. `make install PREFIX=/usr` after a plain `make`.
PATHS_STAMP := $(B)/paths.stamp
PATHS := $(PREFIX) $(LIBDIR) $(INCDIR) $(DATADIR)
$(PATHS_STAMP): FORCE
	@mkdir -p $(@D)
	@echo '$(PATHS)' | cmp -s - $@ || echo '$(PATHS)' > $@
$(B)/src/io/datadir.o: $(PATHS_STAMP)
$(B)/src/io/datadir.o: ALL_CFLAGS += -DBS_DATADIR='"$(DATADIR)"'
$(B)/src/cli/front_gui.o: $(PATHS_STAMP)
$(B)/src/cli/front_gui.o: ALL_CFLAGS += -DBS_GUI_DIR='"$(LIBDIR)/bearingsim"' \
	-DBS_GUI_DIR_FROM_PREFIX='"$(patsubst $(PREFIX)/%,%,$(LIBDIR))/bearingsim"'
FORCE:

$(B)/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

$(CORE_LIB): $(CORE_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(CORE_SO): $(CORE_PIC)
	$(CC) -shared -Wl,-soname,libbearingsim.so.$(SOMAJOR) $(LDFLAGS) -o $@ $^ $(CORE_LIBS)
	@ln -sf libbearingsim.so.$(VERSION) $(B)/libbearingsim.so.$(SOMAJOR)
	@ln -sf libbearingsim.so.$(SOMAJOR) $(B)/libbearingsim.so

$(PC_FILE): Makefile include/bearingsim/version.h $(PATHS_STAMP)
	@mkdir -p $(@D)
	@{ echo "prefix=$(PREFIX)"; echo "libdir=$(LIBDIR)"; echo "includedir=$(INCDIR)"; echo; \
	   echo "Name: bearingsim"; \
	   echo "Description: ball-bearing defect vibration simulation (core library)"; \
	   echo "Version: $(VERSION)"; \
	   echo "Requires.private: fftw3"; \
	   echo "Cflags: -I\$${includedir}"; \
	   echo "Libs: -L\$${libdir} -lbearingsim"; \
	   echo "Libs.private: -lm -lpthread"; } > $@

$(FRONT_LIB): $(FRONT_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(LIGHT_LIB): $(LIGHT_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

# The program exports its symbols (-rdynamic) and holds every light and core
# object (--whole-archive), so the plugin finds whatever it calls; it links
# only the libraries of the commands that draw nothing.
$(BIN): $(B)/src/cli/main.o $(LIGHT_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS) -rdynamic -o $@ $(B)/src/cli/main.o \
		-Wl,--whole-archive $(LIGHT_LIB) $(CORE_LIB) -Wl,--no-whole-archive \
		$(LIGHT_LIBS) $(CORE_LIBS) -ldl

# Its undefined symbols are the program's, resolved when it is loaded.
$(GUI_SO): $(GUI_PIC)
	$(CC) -shared $(LDFLAGS) -o $@ $^ $(GUI_LIBS)

$(B)/tests/%: tests/%.c $(TEST_SUPPORT_OBJ) $(FRONT_LIB) $(CORE_LIB)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(CMOCKA_CFLAGS) -Itests -Itests/support -o $@ $< $(TEST_SUPPORT_OBJ) \
		$(FRONT_LIB) $(CORE_LIB) $(LDFLAGS) $(CMOCKA_LIBS) $(PKG_LIBS) $(CORE_LIBS)

$(B)/tests/support/%.o: tests/support/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(CMOCKA_CFLAGS) -Itests -Itests/support -c $< -o $@
# Only ever prerequisites of test binaries: keep them between runs.
.SECONDARY: $(TEST_SUPPORT_OBJ)

$(B)/bench/%: tests/bench/%.c $(FRONT_LIB) $(CORE_LIB)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests -Itests/support -o $@ $< $(FRONT_LIB) $(CORE_LIB) $(LDFLAGS) \
		$(PKG_LIBS) $(CORE_LIBS)

$(B)/fuzz/%: tests/fuzz/%.c $(FRONT_LIB) $(CORE_LIB)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -fsanitize=fuzzer -o $@ $< $(FRONT_LIB) $(CORE_LIB) $(LDFLAGS) \
		$(PKG_LIBS) $(CORE_LIBS)

# Runs the built-in default scenario, then the paper's three published cases
# next to the published values, the defect-length study, and the figures.
run: $(BIN) $(GUI_SO)
	@sh tools/make-run.sh $(BIN)

# Unit tests, then end-to-end scripts, one at a time; ends "N passed, N failed".
test: $(TEST_BIN) $(BIN) $(GUI_SO) $(CORE_SO) $(PC_FILE)
	@sh tools/run-tests.sh $(CURDIR)/$(B)/test-results $(CURDIR)/$(BIN) $(addprefix $(CURDIR)/,$(TEST_BIN))

# The two halves of `make test` on their own.
unit: $(TEST_BIN) $(BIN) $(GUI_SO)
	@BS_NO_E2E=1 sh tools/run-tests.sh $(CURDIR)/$(B)/test-results $(CURDIR)/$(BIN) $(addprefix $(CURDIR)/,$(TEST_BIN))

e2e: $(BIN) $(GUI_SO) $(CORE_SO) $(PC_FILE)
	@sh tools/run-tests.sh $(CURDIR)/$(B)/test-results $(CURDIR)/$(BIN)

# The verdict first: whole processes against the targets of issue 14, beside
# the peer (a plain C RK4 of the same model, same compiler and flags), with
# the FFTW wisdom cache in the build directory; then the in-process breakdown.
BENCH_TOOLS := $(B)/bench/targets $(B)/bench/peer_rk4
$(BENCH_TOOLS): $(B)/bench/%: tests/bench/%.c
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) $(CFLAGS) -o $@ $< $(LDFLAGS) -lm

bench: $(BENCH_BIN) $(BENCH_TOOLS) $(BIN) $(GUI_SO)
	@mkdir -p $(B)/bench-cache
	@XDG_CACHE_HOME=$(CURDIR)/$(B)/bench-cache \
		BS_BENCH_COMMIT="$$(git rev-parse --short HEAD 2>/dev/null)" $(B)/bench/targets $(CURDIR)/$(BIN) \
		$(CURDIR)/$(B)/bench/peer_rk4 $(CURDIR)/$(B)/bench/bench_tui $(CURDIR) $(CURDIR)/$(B)/bench.json
	@echo; echo "breakdown (warm, in process):"
	@for b in $(BENCH_BIN); do BS_SRCDIR=$(CURDIR) BS_BIN=$(CURDIR)/$(BIN) $$b || exit 1; done

# Fuzzing has a build directory of its own (clang, libFuzzer, ASan+UBSan);
# each harness runs FUZZ_SECONDS on a scratch copy of its seed corpus, so the
# corpus in the repository only changes when someone adds a seed on purpose.
ifneq ($(FUZZ),)
fuzz-build: $(FUZZ_BIN)
else
fuzz:
	@sh tools/deps.sh fuzz
	@$(MAKE) --no-print-directory FUZZ=1 CC=clang fuzz-build
	@sh tools/run-fuzz.sh $(CURDIR)/build-fuzz $(FUZZ_SECONDS) $(FUZZ_SRC:tests/fuzz/fuzz_%.c=%)
endif

# README.md's parameter list, regenerated from the parameter table.
readme: $(BIN)
	@sh tools/update-readme.sh $(BIN)

install: $(BIN) $(GUI_SO) $(CORE_LIB) $(CORE_SO) $(PC_FILE)
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(DATADIR)/presets $(DESTDIR)$(DATADIR)/themes \
		$(DESTDIR)$(LIBDIR)/bearingsim \
		$(DESTDIR)$(DATADIR)/examples/paper $(DESTDIR)$(MANDIR)/man1 \
		$(DESTDIR)$(LIBDIR) $(DESTDIR)$(PCDIR) $(DESTDIR)$(INCDIR)/bearingsim
	install -m 755 $(BIN) $(DESTDIR)$(BINDIR)/bearingsim
	install -m 755 $(GUI_SO) $(DESTDIR)$(LIBDIR)/bearingsim/$(notdir $(GUI_SO))
	install -m 644 $(CORE_LIB) $(DESTDIR)$(LIBDIR)/libbearingsim.a
	install -m 755 $(CORE_SO) $(DESTDIR)$(LIBDIR)/libbearingsim.so.$(VERSION)
	ln -sf libbearingsim.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libbearingsim.so.$(SOMAJOR)
	ln -sf libbearingsim.so.$(SOMAJOR) $(DESTDIR)$(LIBDIR)/libbearingsim.so
	install -m 644 include/bearingsim/*.h $(DESTDIR)$(INCDIR)/bearingsim/
	install -m 644 $(PC_FILE) $(DESTDIR)$(PCDIR)/bearingsim.pc
	install -m 644 presets/*.cfg $(DESTDIR)$(DATADIR)/presets/
	install -m 644 themes/*.cfg $(DESTDIR)$(DATADIR)/themes/
	install -m 644 examples/paper/*.cfg $(DESTDIR)$(DATADIR)/examples/paper/
	install -m 644 doc/bearingsim.1 $(DESTDIR)$(MANDIR)/man1/bearingsim.1

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/bearingsim $(DESTDIR)$(MANDIR)/man1/bearingsim.1
	rm -f $(DESTDIR)$(LIBDIR)/libbearingsim.a $(DESTDIR)$(LIBDIR)/libbearingsim.so*
	rm -rf $(DESTDIR)$(LIBDIR)/bearingsim
	rm -f $(DESTDIR)$(PCDIR)/bearingsim.pc
	rm -rf $(DESTDIR)$(INCDIR)/bearingsim $(DESTDIR)$(DATADIR)

clean:
	rm -rf build build-san build-fuzz

distclean: clean
	rm -rf figures

help:
	@sed -n '2,11p' Makefile | sed 's/^# \{0,1\}//'

# Header dependencies of every object and binary (gcc -MMD writes FILE.d
# beside each output, named after the output).
-include $(CORE_OBJ:.o=.d) $(CORE_PIC:.o=.d) $(FRONT_OBJ:.o=.d) $(B)/src/cli/main.d \
	$(TEST_SUPPORT_OBJ:.o=.d) $(TEST_BIN:=.d) $(BENCH_BIN:=.d) $(BENCH_TOOLS:=.d) $(FUZZ_BIN:=.d)
