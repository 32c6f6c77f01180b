# (part not built yet)
