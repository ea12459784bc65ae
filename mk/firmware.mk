# mk/firmware.mk - the flight image and the controller's tests on emulated Cortex-M cores
# (docs/firmware.md). Included by the Makefile; `make test` runs firmware-test.
#
#   make firmware       build/firmware/stm32h743/rac_controller.{elf,bin,hex}, its memory use
#                       against DESIGN.md section 6 (the link fails above 64 KiB flash /
#                       32 KiB RAM) and the no-heap check
#   make firmware-test  the image (as above), then three QEMU lanes, each its own build dir:
#                         m7   mps2-an500 Cortex-M7, double: the core's unit tests, the shared
#                              vectors bit for bit against the host, the step budget
#                         m7f  mps2-an500 Cortex-M7, single precision as flown: the vectors by
#                              SNR, the step budget, the flight image's application and stack
#                         m4f  mps2-an386 Cortex-M4F, single precision: the vectors by SNR, the
#                              step budget, no soft-float double in the image
#                       every lane runs even when one fails; the target fails if any did
FW_BUILD := build/firmware
FW_LANES := m7 m7f m4f
FW_CMAKE_m7 := -DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/firmware_c/cmake/arm-none-eabi-m7.cmake -DRAC_FLOAT=OFF
FW_CMAKE_m7f := -DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/firmware_c/cmake/arm-none-eabi-m7.cmake -DRAC_FLOAT=ON
FW_CMAKE_m4f := -DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/firmware_c/cmake/arm-none-eabi-m4f.cmake -DRAC_FLOAT=ON

.PHONY: firmware firmware-test firmware-lint

firmware: deps-test
	cmake -S firmware_c/target -B $(FW_BUILD) -DRAC_TARGET=stm32h743 \
	  -DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/firmware_c/cmake/arm-none-eabi-m7.cmake >/dev/null
	cmake --build $(FW_BUILD) -j2
	@ls -l $(FW_BUILD)/stm32h743/rac_controller.elf $(FW_BUILD)/stm32h743/rac_controller.bin \
	  $(FW_BUILD)/stm32h743/rac_controller.hex

firmware-test: firmware firmware-lint
	@fail=""; for lane in $(FW_LANES); do \
	  dir=build/firmware_$${lane}_target; \
	  case $$lane in m7) flags="$(FW_CMAKE_m7)";; m7f) flags="$(FW_CMAKE_m7f)";; \
	                 m4f) flags="$(FW_CMAKE_m4f)";; esac; \
	  echo "== firmware-test: $$lane ($$dir) =="; \
	  cmake -S firmware_c/target -B $$dir -DRAC_TARGET=mps2 $$flags >/dev/null && \
	  cmake --build $$dir -j2 && \
	  ctest --test-dir $$dir --output-on-failure || fail="$$fail $$lane"; \
	done; \
	if [ -n "$$fail" ]; then echo "firmware-test: FAILED in:$$fail"; exit 1; fi; \
	echo "firmware-test: all lanes passed"

# cppcheck on the board sources no host build compiles (startup, board bring-up, main loop);
# the rest of port/stm32h743 is linted by lint-c through the host register-model tests.
FW_TARGET_ONLY_SOURCES := firmware_c/port/stm32h743/startup_stm32h743.c \
                          firmware_c/port/stm32h743/board.c firmware_c/port/stm32h743/main.c
firmware-lint: deps-test
	cppcheck --enable=warning,style,performance,portability --error-exitcode=1 --inline-suppr -q \
	  --std=c11 --platform=arm32-wchar_t4 -DRAC_USE_FLOAT -D__arm__ \
	  -Ifirmware_c/port/stm32h743 -Ifirmware_c/include -Ifirmware_c/src/link \
	  -Ifirmware_c/generated/design --suppress=missingIncludeSystem \
	  $(FW_TARGET_ONLY_SOURCES)
	@echo "cppcheck (target-only board sources): clean"
