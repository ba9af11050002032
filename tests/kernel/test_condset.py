"""A condition set built from parsed formulas at once (the decoder's way) is the one built item by item."""

import pytest
from hypothesis import given, settings, strategies as st

from minidiarc.agent.script import CondSet
from minidiarc.agent.terms import parse_formula

FORMULAS = st.lists(st.sampled_from(["holding(?a,knife)", "on(?o,table)", "not(touching(?a,?o))",
                                     "graspObj(?a,?o)", "far(?a,toward(?o))"]), max_size=5)


@given(FORMULAS)
@settings(max_examples=200)
def test_a_condition_set_of_parsed_formulas_is_the_one_built_item_by_item(texts):
    formulas = tuple(parse_formula(t) for t in texts)
    fast, plain = CondSet.of_formulas(formulas), CondSet(formulas)
    assert type(fast) is CondSet and fast == plain and hash(fast) == hash(plain) and fast.items == plain.items
    with pytest.raises(AttributeError):
        fast._items = ()
