# filled in by the resgen work
