# Project tools (generators).
