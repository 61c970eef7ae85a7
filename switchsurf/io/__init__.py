"""Readers and writers: switchsurf's native text formats and the field's formats."""
