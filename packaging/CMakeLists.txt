# packaging (CPack) — filled in later
