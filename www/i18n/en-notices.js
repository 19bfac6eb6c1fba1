// The English of the shell's own notices, by id: every page needs it (a notice's `message` is
// English in the scripting API whatever the page's language, www/i18n.js shellNotice); the rest
// of the shell's English is www/i18n/en.js, loaded only by an English page.
export const EN_NOTICES = {
  'notice.screen_unknown': "screen: \"{given}\" is no screen ({screens}); opened on {used}",
  'notice.screen_sets_test': "screen: \"{given}\" sets the test itself; the link's test={test} was not used",
  'notice.fragment_ignored': "The link's part after # is not read (#{fragment}): the lab's state goes after the ?",
  'notice.keep_not_shown': 'keep= holds a kept batch of the breaking test, shown on its screen: this state is not a breaking test',
  'notice.show_unknown': 'show: unknown panel "{name}" ignored (panels: {panels})',
  'notice.lang_unknown': 'lang = "{given}" is not a language of this page ({languages}); it is shown in English',
  'notice.lang_failed': 'The texts of {language} could not be loaded ({error}); the page is shown in English',
  'notice.stress_unknown': "stress: unknown component \"{given}\"; the map opens with its first (components: {components})",
};
