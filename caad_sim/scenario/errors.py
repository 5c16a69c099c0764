"""The one error type for bad input: it names the file, the field and what was expected."""


class SpecError(ValueError):
    def __init__(self, file, field: str, expected: str, got=None):
        self.file, self.field, self.expected, self.got = str(file), field, expected, got
        got_txt = "" if got is None else f", got {got!r}"
        super().__init__(f"{self.file}: field '{field}': expected {expected}{got_txt}")
