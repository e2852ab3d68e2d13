#!/bin/sh
# check-size.sh ELF FLASH_BUDGET RAM_BUDGET
# Prints the avr-size report and fails when flash (text+data) or static RAM
# (data+bss) is over its budget.
set -eu
elf=$1 flash_budget=$2 ram_budget=$3
avr-size --format=avr --mcu=atmega328p "$elf" | grep -E 'Program|Data'
set -- $(avr-size --format=berkeley "$elf" | awk 'NR==2 {print $1, $2, $3}')
text=$1 data=$2 bss=$3
flash=$((text + data)) ram=$((data + bss))
echo "size: flash ${flash} B (budget ${flash_budget}), static RAM ${ram} B (budget ${ram_budget})"
status=0
if [ "$flash" -gt "$flash_budget" ]; then echo "error: flash ${flash} B is over the ${flash_budget} B budget" >&2; status=1; fi
if [ "$ram" -gt "$ram_budget" ]; then echo "error: static RAM ${ram} B is over the ${ram_budget} B budget" >&2; status=1; fi
exit $status
