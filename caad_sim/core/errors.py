"""The one error type for bad input: it names the file, the field and what was expected."""

MAX_MESSAGE = 2000  # characters of outside text (an exception's message, a value) kept in an error


def short(text: str, limit: int = MAX_MESSAGE) -> str:
    """`text` cut to `limit` characters, saying how much was cut: a policy's 50 MiB exception
    message must not become a 50 MiB route_info.json or error line."""
    text = str(text)
    return text if len(text) <= limit else f"{text[:limit]}... [{len(text) - limit} more characters cut]"


class SpecError(ValueError):
    def __init__(self, file, field: str, expected: str, got=None):
        self.file, self.field, self.expected, self.got = str(file), field, expected, got
        got_txt = "" if got is None else f", got {short(repr(got), 300)}"
        expected = short(" ".join(str(expected).split()))  # always one line: the CLI promises exactly one
        one_line = lambda t: t if "\n" not in t and "\r" not in t else repr(t)[1:-1]  # noqa: E731
        super().__init__(f"{one_line(self.file)}: field '{one_line(str(field))}': expected {expected}{got_txt}")

    def __reduce__(self):  # raised in a worker, re-raised in the main process: pickled by its fields
        return (SpecError, (self.file, self.field, self.expected, self.got))
