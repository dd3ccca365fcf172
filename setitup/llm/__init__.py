"""Talking to language models: a client with an owned response cache and an exchange log
(``client``, ``store``), and parsing what models answer as data (``parse``). The planners in
``setitup.planning`` build on these; providers are plugins (``setitup.providers``)."""

from setitup.llm.client import LLMClient, connect

__all__ = ["LLMClient", "connect"]
