# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# A configuration without a source (tests of commands that need one).
config_version: 1
