"""The one error type for bad input: it names the file, the field and what was expected."""


class SpecError(ValueError):
    def __init__(self, file, field: str, expected: str, got=None):
        self.file, self.field, self.expected, self.got = str(file), field, expected, got
        got_txt = "" if got is None else f", got {got!r}"
        expected = " ".join(str(expected).split())  # always one line: the CLI promises exactly one
        one_line = lambda t: t if "\n" not in t and "\r" not in t else repr(t)[1:-1]  # noqa: E731
        super().__init__(f"{one_line(self.file)}: field '{one_line(str(field))}': expected {expected}{got_txt}")

    def __reduce__(self):  # raised in a worker, re-raised in the main process: pickled by its fields
        return (SpecError, (self.file, self.field, self.expected, self.got))
