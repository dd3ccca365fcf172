"""The LLMProvider interface: how the LLM planner reaches a language model.

Providers are plugins (``setitup.llm_providers``) so that hosted APIs, local servers and
offline replays of recorded answers all slot in the same way. A provider's answer is untrusted
text: the planner validates it before use and never executes it.
"""

from __future__ import annotations

from abc import ABC, abstractmethod


class LLMProvider(ABC):
    """Set ``name`` and ``description``; implement ``complete``."""

    name: str
    description: str = ""
    #: True when the provider needs no network and no key (usable in tests and CI).
    offline: bool = False

    @abstractmethod
    def complete(self, messages: list[dict[str, str]], **options: object) -> str:
        """Return the model's reply to a chat ``messages`` list (``role``/``content`` dicts)."""

    def __repr__(self) -> str:
        return f"<LLMProvider {self.name}>"
